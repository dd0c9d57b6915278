# Particle tests (label particles): physics invariants on both paths, GPU against CPU,
# bad input, and balls drawn with the sphere-traced scene. The GPU cases need an X
# server: xvfb-run -a -s "-screen 0 1024x768x24" ctest -L particles.
set(_sdftrace_particle_libs
  SDFTrace::Particles
  SDFTrace::Core
  SDFTrace::Rendering
  VTK::RenderingOpenGL2
  VTK::InteractionStyle
  VTK::FiltersSources
  VTK::IOImage
  sdftrace_test_xdisplay) # Testing/Rendering/SDFXDisplay.h

foreach (_test
    TestSDFBallCollisions
    TestSDFParticleFilter
    TestSDFParticlePhysics
    TestSDFParticleRender)
  sdftrace_add_gtest(${_test} SOURCES ${_test}.cxx SDFParticleTestUtilities.cxx
    LIBRARIES ${_sdftrace_particle_libs} LABELS particles)
  vtk_module_autoinit(TARGETS ${_test} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endforeach ()

# The interactive app of Examples/Cxx (SDFBallsApp), driven by timer and key events.
sdftrace_add_gtest(TestSDFBallsApp
  SOURCES TestSDFBallsApp.cxx "${PROJECT_SOURCE_DIR}/Examples/Cxx/SDFBallsApp.cxx"
    SDFParticleTestUtilities.cxx
  LIBRARIES ${_sdftrace_particle_libs} VTK::FiltersCore LABELS particles)
target_include_directories(TestSDFBallsApp PRIVATE "${PROJECT_SOURCE_DIR}/Examples/Cxx")
vtk_module_autoinit(TARGETS TestSDFBallsApp MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

# The simulate command, called as a function, from the tool's library of commands.
get_property(_sdftrace_commands TARGET sdftrace_commands PROPERTY SDFTRACE_COMMANDS)
if ("simulate" IN_LIST _sdftrace_commands)
  sdftrace_add_gtest(TestSDFSimulateCommand
    SOURCES TestSDFSimulateCommand.cxx SDFParticleTestUtilities.cxx
    LIBRARIES sdftrace_commands ${_sdftrace_particle_libs} VTK::IOXML LABELS particles)
  vtk_module_autoinit(TARGETS TestSDFSimulateCommand
    MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endif ()

# The Python example (Examples/Python/particles_default_scene.py), with the `sdftrace`
# package from the build tree.
if (SDFTRACE_ENABLE_PYTHON)
  add_test(NAME sdftrace.particles.python.example
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/particles_default_scene.py"
      "${SDFTRACE_TEST_OUTPUT_DIR}/particles-example")
  set_tests_properties(sdftrace.particles.python.example PROPERTIES
    LABELS "particles;python" TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}"
    PASS_REGULAR_EXPRESSION "wrote .*balls_180.png")
endif ()
