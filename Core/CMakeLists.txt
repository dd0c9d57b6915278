set(classes
  vtkSDFBend
  vtkSDFBlend
  vtkSDFBlobs
  vtkSDFBox
  vtkSDFCappedCylinder
  vtkSDFCapsule
  vtkSDFCone
  vtkSDFCylinder
  vtkSDFDifference
  vtkSDFEllipsoid
  vtkSDFGLSLWriter
  vtkSDFIntersection
  vtkSDFNode
  vtkSDFNodeFactory
  vtkSDFNonUniformScale
  vtkSDFOnion
  vtkSDFPlane
  vtkSDFRotate
  vtkSDFRound
  vtkSDFRoundedBox
  vtkSDFScale
  vtkSDFSmoothDifference
  vtkSDFSmoothIntersection
  vtkSDFSmoothUnion
  vtkSDFSphere
  vtkSDFTorus
  vtkSDFTranslate
  vtkSDFTwist
  vtkSDFUnaryNode
  vtkSDFUnion)

set(private_headers
  vtkSDFNodeUtilities.h
  vtkSDFShared.h)

sdftrace_embed_shaders(shader FILES
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfPrimitives.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfOperators.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfDeform.glsl")

vtk_module_add_module(SDFTrace::Core
  CLASSES ${classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers})
vtk_module_include(SDFTrace::Core
  PUBLIC "$<BUILD_INTERFACE:${GLM_INCLUDE_DIR}>"
  PRIVATE "${PROJECT_SOURCE_DIR}/Shaders/sdf" "${NLOHMANN_JSON_INCLUDE_DIR}")
