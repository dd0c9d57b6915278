# Sampling and meshing benchmark of SDFTrace::Filters (an executable, not a test).
add_executable(sdftrace_filters_benchmark sdftrace_filters_benchmark.cxx)
target_link_libraries(sdftrace_filters_benchmark PRIVATE
  SDFTrace::Filters SDFTrace::Core
  VTK::CommonCore VTK::CommonExecutionModel VTK::FiltersCore VTK::ImagingHybrid)
if (SDFTRACE_HAVE_OPENVDB)
  # The level-set rows compare with OpenVDB's own createLevelSetSphere.
  target_link_libraries(sdftrace_filters_benchmark PRIVATE OpenVDB::openvdb Imath::Imath)
  target_compile_definitions(sdftrace_filters_benchmark PRIVATE SDFTRACE_HAVE_OPENVDB=1)
endif ()
