# The sdftrace tool: `render` always; the other sub-commands with the modules they use.
set(sdftrace_sources sdftrace.cxx)
set(sdftrace_libraries SDFTrace::Core SDFTrace::Rendering
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage VTK::IOXML)
set(sdftrace_definitions)
if (TARGET SDFTrace::Filters AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/sdftraceSampleCommands.cxx")
  list(APPEND sdftrace_sources sdftraceSampleCommands.cxx)
  list(APPEND sdftrace_libraries SDFTrace::Filters VTK::IOGeometry VTK::IOPLY VTK::FiltersCore
    VTK::ImagingCore VTK::vtksys)
  list(APPEND sdftrace_definitions SDFTRACE_HAVE_SAMPLE_COMMANDS)
endif ()
if (TARGET SDFTrace::Filters AND SDFTRACE_HAVE_OPENVDB AND
    EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/sdftraceVdbCommands.cxx")
  list(APPEND sdftrace_sources sdftraceVdbCommands.cxx)
  # Without SDFTRACE_HAVE_OPENVDB the commands compile as stubs that say so.
  list(APPEND sdftrace_definitions SDFTRACE_HAVE_VDB_COMMANDS SDFTRACE_HAVE_OPENVDB=1)
endif ()
if (TARGET SDFTrace::Particles AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/sdftraceSimulateCommand.cxx")
  list(APPEND sdftrace_sources sdftraceSimulateCommand.cxx)
  list(APPEND sdftrace_libraries SDFTrace::Particles)
  list(APPEND sdftrace_definitions SDFTRACE_HAVE_SIMULATE_COMMAND)
endif ()

add_executable(sdftrace ${sdftrace_sources})
target_link_libraries(sdftrace PRIVATE ${sdftrace_libraries})
target_compile_definitions(sdftrace PRIVATE ${sdftrace_definitions})
vtk_module_autoinit(TARGETS sdftrace MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS sdftrace RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
