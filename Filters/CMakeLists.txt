# Classes are listed in two groups so each engineer edits only their own list.
set(sampling_classes)   # sources, sampling, meshing, mesh accuracy (Sources.cmake, Sampling.cmake)
set(sampling_headers)   # their headers that are not classes (Sampling.cmake)
set(openvdb_classes)    # OpenVDB level-set IO (OpenVDB.cmake), with SDFTRACE_ENABLE_OPENVDB
include("${CMAKE_CURRENT_SOURCE_DIR}/Sampling.cmake")
include("${CMAKE_CURRENT_SOURCE_DIR}/Sources.cmake")
if (SDFTRACE_ENABLE_OPENVDB)
  include("${CMAKE_CURRENT_SOURCE_DIR}/OpenVDB.cmake")
endif ()

vtk_module_add_module(SDFTrace::Filters
  CLASSES ${sampling_classes} ${openvdb_classes}
  NOWRAP_HEADERS ${sampling_headers})
vtk_module_include(SDFTrace::Filters PRIVATE "${PROJECT_SOURCE_DIR}/Core"
  "${NLOHMANN_JSON_INCLUDE_DIR}")
if (SDFTRACE_ENABLE_OPENVDB)
  # Private: no public header names an OpenVDB type. The writer uses TBB directly.
  vtk_module_link(SDFTrace::Filters PRIVATE OpenVDB::openvdb Imath::Imath TBB::tbb)
  vtk_module_definitions(SDFTrace::Filters PRIVATE SDFTRACE_HAVE_OPENVDB=1)
endif ()
