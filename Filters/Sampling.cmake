# Sampling, meshing and mesh accuracy classes of SDFTrace::Filters (included by
# Filters/CMakeLists.txt). vtkSDFSamplingUtilities.h is a private header of these classes.
list(APPEND sampling_classes
  vtkSDFMeshAccuracy
  vtkSDFMesher
  vtkSDFSampler)
# Installed with the public headers (vtkSDFSampler.h and vtkSDFMesher.h include it); the
# wrappers read it through them.
list(APPEND sampling_headers vtkSDFGridMacros.h)
