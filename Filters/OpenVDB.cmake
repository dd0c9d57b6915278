# OpenVDB level-set IO (included by Filters/CMakeLists.txt when OpenVDB and Imath are
# found; that file links OpenVDB::openvdb and Imath::Imath privately).
list(APPEND openvdb_classes
  vtkSDFOpenVDBReader
  vtkSDFOpenVDBWriter)
