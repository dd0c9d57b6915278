# Sampling, meshing and mesh accuracy classes of SDFTrace::Filters (included by
# Filters/CMakeLists.txt). vtkSDFSamplingUtilities.h is a private header of these classes.
list(APPEND sampling_classes
  vtkSDFMeshAccuracy
  vtkSDFMesher
  vtkSDFSampler)
