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
