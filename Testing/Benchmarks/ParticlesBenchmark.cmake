# The particle benchmark (included by Testing/Benchmarks/CMakeLists.txt): ball-steps per
# second of vtkSDFParticleFilter, GPU and CPU paths, in the default scene.
if (TARGET SDFTrace::Particles)
  add_executable(sdftrace_particles_benchmark sdftrace_particles_benchmark.cxx)
  target_link_libraries(sdftrace_particles_benchmark PRIVATE
    SDFTrace::Particles SDFTrace::Core VTK::RenderingOpenGL2 VTK::CommonSystem)
  vtk_module_autoinit(TARGETS sdftrace_particles_benchmark MODULES VTK::RenderingOpenGL2)
endif ()
