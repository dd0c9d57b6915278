# SDFTrace::Particles: vtkSDFParticleFilter, its emitter and its two engines. These are
# private classes (not installed, not wrapped); the step itself is the shared GLSL/C++
# file Shaders/particles/sdfParticleStep.glsl.
set(classes
  vtkSDFParticleFilter)

set(private_classes
  vtkSDFParticleCPUSimulator
  vtkSDFParticleCollisions
  vtkSDFParticleEmitter
  vtkSDFParticleGPUCollisions
  vtkSDFParticleGPUSimulator
  vtkSDFParticleSimulator)

set(private_headers
  vtkSDFParticleShared.h
  vtkSDFParticleState.h)

sdftrace_embed_shaders(shader FILES
  "${PROJECT_SOURCE_DIR}/Shaders/particles/sdfParticleStep.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/particles/sdfParticleCollide.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/particles/sdfParticlePassFS.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/particles/sdfParticleCollideFS.glsl")

vtk_module_add_module(SDFTrace::Particles
  CLASSES ${classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers})
# The CPU side #includes the shared step as C++.
vtk_module_include(SDFTrace::Particles PRIVATE "${PROJECT_SOURCE_DIR}/Shaders/particles")
# As in Core: nothing here reads errno, so sqrt (a length per ball and sub-step) is one
# instruction instead of a test and a possible call.
vtk_module_compile_options(SDFTrace::Particles
  PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>")
