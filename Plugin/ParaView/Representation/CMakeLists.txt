# The representation and its mapper; wrapped for ParaView's client-server layer by the
# plugin (SDFTrace/CMakeLists.txt).
vtk_module_add_module(SDFTrace::ParaView
  CLASSES
    vtkSDFSurfaceMapper
    vtkSDFSurfaceRepresentation)
