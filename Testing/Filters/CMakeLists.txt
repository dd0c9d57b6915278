# Filters unit tests (label filters): sampling, meshing and mesh accuracy.
set(_filters_test_libraries
  SDFTrace::Filters SDFTrace::Core
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore
  VTK::ImagingHybrid)
sdftrace_add_gtest(TestSDFSampler SOURCES TestSDFSampler.cxx
  LIBRARIES ${_filters_test_libraries} LABELS filters)
sdftrace_add_gtest(TestSDFMesher SOURCES TestSDFMesher.cxx
  LIBRARIES ${_filters_test_libraries} LABELS filters)

# OpenVDB level-set tests, maintained in their own file.
include(OpenVDBTests.cmake OPTIONAL)
include(SourcesTests.cmake OPTIONAL)

# sdftrace's sample, mesh and compare commands (Tools/sdftraceSampleCommands.cxx), run by a
# Python unittest. It runs the real sdftrace once Tools/sdftrace.cxx dispatches them, and
# until then a driver with just these commands.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/Tools/sdftrace.cxx")
file(READ "${PROJECT_SOURCE_DIR}/Tools/sdftrace.cxx" _sdftrace_main)
if (TARGET sdftrace AND _sdftrace_main MATCHES "SampleCommand")
  set(_sdftrace_cli "$<TARGET_FILE:sdftrace>")
else ()
  add_executable(sdftrace_filters_cli sdftraceFiltersCLI.cxx
    "${PROJECT_SOURCE_DIR}/Tools/sdftraceSampleCommands.cxx")
  target_include_directories(sdftrace_filters_cli PRIVATE "${PROJECT_SOURCE_DIR}/Tools")
  target_link_libraries(sdftrace_filters_cli PRIVATE
    SDFTrace::Filters SDFTrace::Rendering SDFTrace::Core
    VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage VTK::IOXML VTK::IOGeometry
    VTK::IOPLY VTK::ImagingCore VTK::vtksys)
  vtk_module_autoinit(TARGETS sdftrace_filters_cli
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  set(_sdftrace_cli "$<TARGET_FILE:sdftrace_filters_cli>")
endif ()
# sample and mesh need no display; compare renders (under Xvfb, or skipped without one).
add_test(NAME sdftrace.filters.cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_filters_cli.py"
    "${_sdftrace_cli}" "${SDFTRACE_TEST_OUTPUT_DIR}/filters-cli" "${SDFTRACE_SCENES_DIR}"
    SampleTest MeshTest)
set_tests_properties(sdftrace.filters.cli PROPERTIES LABELS "filters;tools" TIMEOUT 120)
add_test(NAME sdftrace.filters.compare
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_filters_cli.py"
    "${_sdftrace_cli}" "${SDFTRACE_TEST_OUTPUT_DIR}/filters-compare" "${SDFTRACE_SCENES_DIR}"
    CompareTest)
set_tests_properties(sdftrace.filters.compare PROPERTIES LABELS "filters;tools;rendering"
  TIMEOUT 300)
