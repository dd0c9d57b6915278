# The sdftrace tool. Its commands are one static library, sdftrace_commands, which the
# executable and the tests that call a command as a function link: `render` always, the
# other commands with the modules they use.
set(sdftrace_commands_sources
  sdftraceCommands.cxx
  sdftraceIO.cxx
  sdftraceOptionParser.cxx
  sdftraceRenderCommand.cxx)
set(sdftrace_commands_libraries SDFTrace::Core SDFTrace::Rendering
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage VTK::IOXML)
set(sdftrace_commands_definitions)
# The names of the commands built, for the tests (property SDFTRACE_COMMANDS).
set(sdftrace_command_names render)
if (TARGET SDFTrace::Filters)
  list(APPEND sdftrace_commands_sources sdftraceSampleCommands.cxx sdftraceCompareCommand.cxx)
  list(APPEND sdftrace_commands_libraries SDFTrace::Filters VTK::IOGeometry VTK::IOPLY
    VTK::FiltersCore VTK::ImagingCore VTK::vtksys)
  list(APPEND sdftrace_commands_definitions SDFTRACE_HAVE_SAMPLE_COMMANDS)
  list(APPEND sdftrace_command_names sample mesh compare)
endif ()
if (TARGET SDFTrace::Filters AND SDFTRACE_HAVE_OPENVDB)
  list(APPEND sdftrace_commands_sources sdftraceVdbCommands.cxx)
  # Without SDFTRACE_HAVE_OPENVDB the commands compile as stubs that say so.
  list(APPEND sdftrace_commands_definitions SDFTRACE_HAVE_VDB_COMMANDS SDFTRACE_HAVE_OPENVDB=1)
  list(APPEND sdftrace_command_names vdb vdb-import)
endif ()
if (TARGET SDFTrace::Particles)
  list(APPEND sdftrace_commands_sources sdftraceSimulateCommand.cxx)
  list(APPEND sdftrace_commands_libraries SDFTrace::Particles)
  list(APPEND sdftrace_commands_definitions SDFTRACE_HAVE_SIMULATE_COMMAND)
  list(APPEND sdftrace_command_names simulate)
endif ()

# compare's plot script, where the build and the install put it: share/sdftrace/ beside
# bin/, found from the running binary's directory.
set(sdftrace_plot_script_dir "${CMAKE_INSTALL_DATADIR}/sdftrace")
file(RELATIVE_PATH sdftrace_plot_script_from_bindir "/prefix/${CMAKE_INSTALL_BINDIR}"
  "/prefix/${sdftrace_plot_script_dir}/sdftrace_compare_plot.py")
configure_file(sdftrace_compare_plot.py
  "${CMAKE_BINARY_DIR}/${sdftrace_plot_script_dir}/sdftrace_compare_plot.py" COPYONLY)
install(FILES sdftrace_compare_plot.py DESTINATION "${sdftrace_plot_script_dir}")

add_library(sdftrace_commands STATIC ${sdftrace_commands_sources})
target_include_directories(sdftrace_commands PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(sdftrace_commands PUBLIC ${sdftrace_commands_libraries})
target_compile_definitions(sdftrace_commands PRIVATE ${sdftrace_commands_definitions}
  "SDFTRACE_PLOT_SCRIPT_FROM_BINDIR=\"${sdftrace_plot_script_from_bindir}\"")
set_property(TARGET sdftrace_commands PROPERTY SDFTRACE_COMMANDS ${sdftrace_command_names})
vtk_module_autoinit(TARGETS sdftrace_commands MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_executable(sdftrace sdftrace.cxx)
target_link_libraries(sdftrace PRIVATE sdftrace_commands)
vtk_module_autoinit(TARGETS sdftrace MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS sdftrace RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
