# Classes are listed in two groups so each engineer edits only their own list.
set(sampling_classes)   # sampling, meshing, mesh accuracy (Filters/Sampling.cmake)
set(openvdb_classes)    # OpenVDB level-set IO (Filters/OpenVDB.cmake)
include("${CMAKE_CURRENT_SOURCE_DIR}/Sampling.cmake" OPTIONAL)
include("${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake" OPTIONAL)
if (SDFTRACE_HAVE_OPENVDB)
  include("${CMAKE_CURRENT_SOURCE_DIR}/OpenVDB.cmake" OPTIONAL)
endif ()

vtk_module_add_module(SDFTrace::Filters
  CLASSES ${sampling_classes} ${openvdb_classes})
vtk_module_include(SDFTrace::Filters PRIVATE "${PROJECT_SOURCE_DIR}/Core")
if (SDFTRACE_HAVE_OPENVDB AND openvdb_classes)
  vtk_module_link(SDFTrace::Filters PRIVATE OpenVDB::openvdb Imath::Imath)
  vtk_module_definitions(SDFTrace::Filters PRIVATE SDFTRACE_HAVE_OPENVDB=1)
endif ()
