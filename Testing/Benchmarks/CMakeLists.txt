# Benchmarks: executables, not tests (numbers depend on the machine).
add_executable(sdftrace_benchmark sdftrace_benchmark.cxx)
target_link_libraries(sdftrace_benchmark PRIVATE
  SDFTrace::Core SDFTrace::Rendering
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::ImagingHybrid VTK::FiltersCore)
vtk_module_autoinit(TARGETS sdftrace_benchmark MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

if (SDFTRACE_ENABLE_FILTERS)
  include(FiltersBenchmark.cmake)
endif ()
if (SDFTRACE_ENABLE_PARTICLES)
  include(ParticlesBenchmark.cmake)
endif ()

# Wide scenes: unions of 10 to 10,000 spheres, data-driven runs against the plain emission.
add_executable(sdftrace_wide_benchmark sdftrace_wide_benchmark.cxx)
target_link_libraries(sdftrace_wide_benchmark PRIVATE
  SDFTrace::Core SDFTrace::Rendering VTK::RenderingOpenGL2 VTK::InteractionStyle)
vtk_module_autoinit(TARGETS sdftrace_wide_benchmark MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
