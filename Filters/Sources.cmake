# SDF sources and SDF-to-SDF filters of SDFTrace::Filters (included by
# Filters/CMakeLists.txt): scenes and primitives as pipeline data (a box carrying the
# node tree's JSON in its field data, vtkSDFFieldData), CSG and transform filters on it.
list(APPEND sampling_classes
  vtkSDFCombine
  vtkSDFLevelSetFilter
  vtkSDFPrimitiveSource
  vtkSDFSceneSource
  vtkSDFTransformFilter)
