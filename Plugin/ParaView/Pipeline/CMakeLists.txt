# Pipeline forms of the Filters classes that take their SDF through SetSDF(): each reads
# the SDF from an input's field data (vtkSDFFieldData), so ParaView can chain them after
# the SDF sources; and the particle filter with the SDF on its first port. Wrapped for
# ParaView by the plugin (SDFTrace/CMakeLists.txt).
set(classes
  vtkSDFMeshAccuracyFilter
  vtkSDFMeshFilter
  vtkSDFParticlePipelineFilter
  vtkSDFSampleFilter)
if (SDFTRACE_ENABLE_OPENVDB)
  list(APPEND classes vtkSDFOpenVDBFileWriter)
endif ()
if (NOT SDFTRACE_ENABLE_PARTICLES)
  list(REMOVE_ITEM classes vtkSDFParticlePipelineFilter)
endif ()
vtk_module_add_module(SDFTrace::ParaViewPipeline
  CLASSES ${classes}
  PRIVATE_HEADERS vtkSDFPipelineUtilities.h)
