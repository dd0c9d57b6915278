# The representation and its mapper; wrapped for ParaView's client-server layer by the
# plugin (SDFTrace/CMakeLists.txt).
vtk_module_add_module(SDFTrace::ParaView
  CLASSES
    vtkSDFSurfaceMapper
    vtkSDFSurfaceRepresentation
  SOURCES
    vtkSDFXDisplayHold.cxx)

# With X, every process that loads the plugin holds one X connection
# (vtkSDFXDisplayHold.cxx).
find_package(X11 QUIET)
if (X11_FOUND)
  vtk_module_link(SDFTrace::ParaView PRIVATE X11::X11)
  vtk_module_definitions(SDFTrace::ParaView PRIVATE SDFTRACE_HAVE_X11)
endif ()
