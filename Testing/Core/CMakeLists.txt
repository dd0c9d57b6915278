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
