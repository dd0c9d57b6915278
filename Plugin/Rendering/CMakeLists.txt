set(classes
  vtkSDFFieldDataPass
  vtkSDFMapper
  vtkSDFPicker
  vtkSDFProxyGeometry
  vtkSDFRenderPasses
  vtkSDFSceneTextures
  vtkSDFSceneBuilder)

sdftrace_embed_shaders(shader FILES
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfTraceDec.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfTraceImpl.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfShadeImpl.glsl")

vtk_module_add_module(SDFTrace::Rendering
  CLASSES ${classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
