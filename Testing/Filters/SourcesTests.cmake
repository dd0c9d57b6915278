# SDF sources and SDF-to-SDF filters (label filters): vtkSDFSceneSource,
# vtkSDFPrimitiveSource, vtkSDFCombine, vtkSDFTransformFilter and vtkSDFFieldData.
sdftrace_add_gtest(TestSDFSources SOURCES TestSDFSources.cxx
  LIBRARIES SDFTrace::Filters SDFTrace::Core VTK::CommonExecutionModel VTK::CommonDataModel
  LABELS filters)

# vtkSDFLevelSetFilter: an image of distances as SDF data (a grid node and its arrays).
sdftrace_add_gtest(TestSDFLevelSetFilter SOURCES TestSDFLevelSetFilter.cxx
  LIBRARIES SDFTrace::Filters SDFTrace::Core VTK::CommonExecutionModel VTK::CommonDataModel
  LABELS filters)
