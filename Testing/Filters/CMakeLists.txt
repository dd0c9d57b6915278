# Filters unit tests (label filters): sampling, meshing and mesh accuracy.
set(_filters_test_libraries
  SDFTrace::Filters SDFTrace::Core
  VTK::CommonExecutionModel VTK::FiltersCore VTK::FiltersGeneral VTK::ImagingCore
  VTK::ImagingHybrid)
sdftrace_add_gtest(TestSDFSampler SOURCES TestSDFSampler.cxx
  LIBRARIES ${_filters_test_libraries} LABELS filters)
sdftrace_add_gtest(TestSDFMesher SOURCES TestSDFMesher.cxx
  LIBRARIES ${_filters_test_libraries} LABELS filters)

# OpenVDB level-set tests (with SDFTRACE_ENABLE_OPENVDB), maintained in their own file.
if (SDFTRACE_ENABLE_OPENVDB)
  include(OpenVDBTests.cmake)
endif ()
include(SourcesTests.cmake)

# sdftrace's sample, mesh and compare commands (Tools/sdftraceSampleCommands.cxx and
# Tools/sdftraceCompareCommand.cxx), run by a Python unittest, one CTest test per command.
set(_sdftrace_cli "$<TARGET_FILE:sdftrace>")
# sample and mesh need no display; compare renders (under Xvfb, or skipped without one).
foreach (_case sample mesh compare)
  string(SUBSTRING "${_case}" 0 1 _first)
  string(TOUPPER "${_first}" _first)
  string(SUBSTRING "${_case}" 1 -1 _rest)
  add_test(NAME sdftrace.filters.${_case}
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_filters_cli.py"
      "${_sdftrace_cli}" "${SDFTRACE_TEST_OUTPUT_DIR}/filters-${_case}" "${SDFTRACE_SCENES_DIR}"
      "${_first}${_rest}Test")
  set_tests_properties(sdftrace.filters.${_case} PROPERTIES LABELS "filters;tools" TIMEOUT 180)
endforeach ()
set_property(TEST sdftrace.filters.compare APPEND PROPERTY LABELS rendering)
