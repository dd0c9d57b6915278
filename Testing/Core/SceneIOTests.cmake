# JSON scene format tests (vtkSDFSceneIO, vtkSDFScene, vtkSDFDefaultScene); included
# from Testing/Core/CMakeLists.txt.
sdftrace_add_gtest(TestSDFSceneIO
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/TestSDFSceneIO.cxx
  LIBRARIES SDFTrace::Core
  LABELS core)
