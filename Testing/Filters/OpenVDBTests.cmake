# OpenVDB level-set tests (label filters): the writer against OpenVDB's own sphere, the
# reader and vtkSDFGrid, the `sdftrace vdb` / `vdb-import` commands, and sphere tracing
# of a level set. The render test needs an X server: run under
# xvfb-run -a -s "-screen 0 1024x768x24" ctest -L filters.
if (NOT SDFTRACE_HAVE_OPENVDB)
  return ()
endif ()

# vdb_print (Debian package libopenvdb-tools) is an independent reader of our files.
find_program(SDFTRACE_VDB_PRINT vdb_print)

set(_sdftrace_vdb_libs SDFTrace::Filters SDFTrace::Core OpenVDB::openvdb Imath::Imath)

sdftrace_add_gtest(TestSDFOpenVDBWriter SOURCES TestSDFOpenVDBWriter.cxx
  LIBRARIES ${_sdftrace_vdb_libs} LABELS filters)
sdftrace_add_gtest(TestSDFOpenVDBReader SOURCES TestSDFOpenVDBReader.cxx
  LIBRARIES ${_sdftrace_vdb_libs} LABELS filters)
if (SDFTRACE_VDB_PRINT)
  target_compile_definitions(TestSDFOpenVDBReader PRIVATE
    "SDFTRACE_VDB_PRINT=\"${SDFTRACE_VDB_PRINT}\"")
endif ()

# The commands are called as functions, from the tool's library of commands.
get_property(_sdftrace_commands TARGET sdftrace_commands PROPERTY SDFTRACE_COMMANDS)
if ("vdb" IN_LIST _sdftrace_commands)
  sdftrace_add_gtest(TestSDFOpenVDBCommands SOURCES TestSDFOpenVDBCommands.cxx
    LIBRARIES sdftrace_commands ${_sdftrace_vdb_libs} VTK::IOXML LABELS filters)
endif ()

sdftrace_add_gtest(TestSDFOpenVDBRender SOURCES TestSDFOpenVDBRender.cxx
  LIBRARIES ${_sdftrace_vdb_libs} SDFTrace::Rendering VTK::RenderingOpenGL2
  VTK::InteractionStyle VTK::IOImage VTK::FiltersSources LABELS filters)
vtk_module_autoinit(TARGETS TestSDFOpenVDBRender
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
target_include_directories(TestSDFOpenVDBRender PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Rendering")
