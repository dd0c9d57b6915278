# Examples/Cxx is a separate project using find_package(SDFTrace REQUIRED COMPONENTS ...):
# configured, built and its programs run (its own ctest), once against this build tree and
# once against an install of it, it checks the package configuration a user needs. The
# components are the ones this build has: Rendering, Filters, Particles.
set(_example_components Rendering)
if (SDFTRACE_ENABLE_FILTERS)
  list(APPEND _example_components Filters)
endif ()
if (SDFTRACE_ENABLE_PARTICLES)
  list(APPEND _example_components Particles)
endif ()
string(REPLACE ";" "," _example_components "${_example_components}")

# sdftrace_example_test(<name> <SDFTrace_DIR> <binary dir>)
function (sdftrace_example_test name package_dir binary_dir)
  add_test(NAME ${name}
    COMMAND "${CMAKE_CTEST_COMMAND}"
      --build-and-test "${PROJECT_SOURCE_DIR}/Examples/Cxx" "${binary_dir}"
      --build-generator "${CMAKE_GENERATOR}"
      --build-options "-DSDFTrace_DIR=${package_dir}" "-DCMAKE_BUILD_TYPE=Release"
        "-DSDFTRACE_EXAMPLE_COMPONENTS=${_example_components}"
        "-DSDFTRACE_EXAMPLE_OUTPUT_DIR=${SDFTRACE_TEST_OUTPUT_DIR}/${name}"
      --test-command "${CMAKE_CTEST_COMMAND}" --output-on-failure)
  # The consumer's ctest prints "100% tests passed" only when each program passed.
  set_tests_properties(${name} PROPERTIES
    LABELS "examples;rendering" TIMEOUT 900
    PASS_REGULAR_EXPRESSION "100% tests passed")
endfunction ()

sdftrace_example_test(sdftrace.example.cxx
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
  "${CMAKE_BINARY_DIR}/Examples/Cxx")

# The same from an install prefix inside the build tree (a fixture installs it first).
set(_install_prefix "${SDFTRACE_TEST_OUTPUT_DIR}/install")
add_test(NAME sdftrace.install
  COMMAND "${CMAKE_COMMAND}" --install "${CMAKE_BINARY_DIR}" --prefix "${_install_prefix}")
set_tests_properties(sdftrace.install PROPERTIES
  LABELS "examples" TIMEOUT 300 FIXTURES_SETUP sdftrace_install)
sdftrace_example_test(sdftrace.example.cxx.install
  "${_install_prefix}/${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
  "${CMAKE_BINARY_DIR}/Examples/Cxx-install")
set_tests_properties(sdftrace.example.cxx.install PROPERTIES FIXTURES_REQUIRED sdftrace_install)
