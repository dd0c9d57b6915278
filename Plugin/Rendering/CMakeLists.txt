set(classes
  vtkSDFFieldDataPass
  vtkSDFMapper
  vtkSDFPicker
  vtkSDFProxyGeometry
  vtkSDFRenderPasses
  vtkSDFSceneShader
  vtkSDFSceneExporter
  vtkSDFSceneImporter
  vtkSDFScenePropsSource)

# The field tables of the scene's world sections, shared by the importer and the exporter.
set(private_sources
  vtkSDFSceneFields.cxx
  vtkSDFSceneSections.cxx)
set(private_headers
  vtkSDFSceneFields.h
  vtkSDFSceneSections.h)

sdftrace_embed_shaders(shader FILES
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfTraceDec.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfTraceImpl.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfCoverageImpl.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/trace/sdfShadeImpl.glsl")

vtk_module_add_module(SDFTrace::Rendering
  CLASSES ${classes}
  SOURCES ${shader_sources} ${private_sources}
  PRIVATE_HEADERS ${shader_headers} ${private_headers})
# nlohmann/json (header only) reads and writes the scene sections, as in Core.
vtk_module_include(SDFTrace::Rendering PRIVATE "${NLOHMANN_JSON_INCLUDE_DIR}")
