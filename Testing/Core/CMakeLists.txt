# Core unit tests: one executable per area, each test registered with CTest (label core).
sdftrace_add_gtest(TestSDFNodes SOURCES TestSDFNodes.cxx LIBRARIES SDFTrace::Core LABELS core)
sdftrace_add_gtest(TestSDFLipschitz SOURCES TestSDFLipschitz.cxx LIBRARIES SDFTrace::Core LABELS core)
sdftrace_add_gtest(TestSDFGLSL SOURCES TestSDFGLSL.cxx LIBRARIES SDFTrace::Core LABELS core)

# The scene IO tests live in their own file, maintained separately.
include(SceneIOTests.cmake)
# Bad inputs of the scene readers and expressions (sizes, nesting, long values, UTF-8).
sdftrace_add_gtest(TestSDFSceneLimits SOURCES TestSDFSceneLimits.cxx LIBRARIES SDFTrace::Core LABELS core)
sdftrace_add_gtest(TestSDFFromVTK SOURCES TestSDFFromVTK.cxx LIBRARIES SDFTrace::Core VTK::CommonTransforms LABELS core)
sdftrace_add_gtest(TestSDFAtomicFile SOURCES TestSDFAtomicFile.cxx LIBRARIES SDFTrace::Core LABELS core)
sdftrace_add_gtest(TestSDFLocalBounds SOURCES TestSDFLocalBounds.cxx LIBRARIES SDFTrace::Core LABELS core)
sdftrace_add_gtest(TestSDFDataDrivenUnion SOURCES TestSDFDataDrivenUnion.cxx LIBRARIES SDFTrace::Core LABELS core)
# Batch evaluation in lanes equals Evaluate() for every node kind; vtkSDFLanes.h (private)
# gives the lanes' sine and cosine. The same tests run again on the base (SSE2) loops.
sdftrace_add_gtest(TestSDFLanes SOURCES TestSDFLanes.cxx LIBRARIES SDFTrace::Core LABELS core)
target_include_directories(TestSDFLanes PRIVATE "${PROJECT_SOURCE_DIR}/Core")
# As Core is compiled (Core/CMakeLists.txt): the test's own loops over LaneSinCos() must
# not contract to FMA either.
target_compile_options(TestSDFLanes PRIVATE "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")
add_test(NAME SDFLanes.BaseLoops COMMAND TestSDFLanes)
set_tests_properties(SDFLanes.BaseLoops PROPERTIES ENVIRONMENT SDFTRACE_LANES=base LABELS core)
