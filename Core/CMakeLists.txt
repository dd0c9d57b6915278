# The primitives: each is its shared GLSL function (Shaders/sdf/sdfPrimitives.glsl) and
# one short class declaring it (vtkSDFPrimitive). This list also registers them with
# vtkSDFNodeFactory, so a new primitive is a function, a class and a line here.
set(primitive_classes
  vtkSDFBox
  vtkSDFCappedCylinder
  vtkSDFCapsule
  vtkSDFCone
  vtkSDFCylinder
  vtkSDFEllipsoid
  vtkSDFHexPrism
  vtkSDFPlane
  vtkSDFRoundedBox
  vtkSDFSphere
  vtkSDFTorus)

set(classes
  ${primitive_classes}
  vtkSDFAffine
  vtkSDFBend
  vtkSDFBlend
  vtkSDFBlobs
  vtkSDFBoolean
  vtkSDFDefaultScene
  vtkSDFFieldData
  vtkSDFFoldNode
  vtkSDFFromImplicitFunction
  vtkSDFGLSLWriter
  vtkSDFGrid
  vtkSDFImplicitFunction
  vtkSDFNode
  vtkSDFNodeFactory
  vtkSDFNonUniformScale
  vtkSDFOnion
  vtkSDFPrimitive
  vtkSDFRotate
  vtkSDFRound
  vtkSDFScale
  vtkSDFScene
  vtkSDFSceneIO
  vtkSDFSmoothBoolean
  vtkSDFTranslate
  vtkSDFTwist
  vtkSDFUnaryNode)

set(primitive_includes "")
set(primitive_rows "")
foreach (class IN LISTS primitive_classes)
  string(APPEND primitive_includes "#include \"${class}.h\"\n")
  string(APPEND primitive_rows "  []() -> vtkSDFPrimitive* { return ${class}::New(); },\n")
endforeach ()
configure_file(vtkSDFPrimitiveTable.h.in
  "${CMAKE_CURRENT_BINARY_DIR}/vtkSDFPrimitiveTable.h" @ONLY)

set(private_headers
  vtkSDFChildBVH.h
  vtkSDFErrorCatcher.h
  vtkSDFFoldDefinition.h
  vtkSDFJSON.h
  vtkSDFLanes.h
  vtkSDFNodeJSONKind.h
  vtkSDFNodeReader.h
  vtkSDFNodeUtilities.h
  vtkSDFNodeWriter.h
  vtkSDFPrimitiveDefinition.h
  vtkSDFShared.h
  vtkSDFText.h
  vtkSDFUnaryDefinition.h
  "${CMAKE_CURRENT_BINARY_DIR}/vtkSDFPrimitiveTable.h")

sdftrace_embed_shaders(shader FILES
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfPrimitives.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfOperators.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfDeform.glsl"
  "${PROJECT_SOURCE_DIR}/Shaders/sdf/sdfChildBVH.glsl")

# The default scene (vtkSDFDefaultScene) is embedded like the shaders; the copy gives
# the generated string a name that is a valid identifier ("default" is a keyword).
configure_file("${PROJECT_SOURCE_DIR}/Examples/scenes/default.json"
  "${CMAKE_CURRENT_BINARY_DIR}/sdftraceDefaultScene.json" COPYONLY)
sdftrace_embed_shaders(scene FILES "${CMAKE_CURRENT_BINARY_DIR}/sdftraceDefaultScene.json")

# vtkSDFNode's evaluation, bounds and Lipschitz constant live in a .cxx of their own; the
# JSON of node trees is read and written by the helpers behind vtkSDFSceneIO.
set(private_sources
  vtkSDFChildBVH.cxx
  vtkSDFErrorCatcher.cxx
  vtkSDFJSON.cxx
  vtkSDFNodeEvaluation.cxx
  vtkSDFNodeGLSL.cxx
  vtkSDFNodeReader.cxx
  vtkSDFNodeWriter.cxx
  vtkSDFText.cxx)
vtk_module_add_module(SDFTrace::Core
  CLASSES ${classes}
  NOWRAP_HEADERS vtkSDFAtomicFile.h vtkSDFClassMacros.h vtkSDFPointBatch.h
  SOURCES vtkSDFAtomicFile.cxx ${private_sources} ${shader_sources} ${scene_sources}
  PRIVATE_HEADERS ${private_headers} ${shader_headers} ${scene_headers})
# GLM is public (vtkSDFNode.h takes glm vectors): consumers find it through
# SDFTraceConfig.cmake. nlohmann/json is private, header only.
vtk_module_link(SDFTrace::Core PUBLIC glm::glm)
vtk_module_include(SDFTrace::Core
  PRIVATE "${PROJECT_SOURCE_DIR}/Shaders/sdf" "${NLOHMANN_JSON_INCLUDE_DIR}")
# Nothing in Core reads errno; without it sqrt is one instruction instead of a call for
# negative arguments, in every distance formula. No distance depends on the sign of a zero
# (GLSL does not keep it either); without it abs() is a mask instead of a branch that
# random points mispredict. Nothing traps on floating-point exceptions either; without
# that assumption the compiler may not evaluate both sides of a select (max(q, 0) * q), and
# the batch loops over lanes (vtkSDFLanes.h) keep branches that stop the vectoriser. None of
# the three changes a value. Without contraction, the AVX2 copies of those loops never fuse
# a multiply and an add into an FMA, so they compute the same bits as the scalar code.
vtk_module_compile_options(SDFTrace::Core PRIVATE
  "$<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno;-fno-signed-zeros;-fno-trapping-math;-ffp-contract=off>")
