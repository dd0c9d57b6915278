# Examples/Cxx is a separate project using find_package(SDFTrace) on this build tree:
# configuring, building and running it checks the package configuration a user needs.
add_test(NAME sdftrace.example.cxx
  COMMAND "${CMAKE_CTEST_COMMAND}"
    --build-and-test "${PROJECT_SOURCE_DIR}/Examples/Cxx" "${CMAKE_BINARY_DIR}/Examples/Cxx"
    --build-generator "${CMAKE_GENERATOR}"
    --build-options "-DSDFTrace_DIR=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
      "-DCMAKE_BUILD_TYPE=Release"
    --test-command "${CMAKE_BINARY_DIR}/Examples/Cxx/DefaultScene"
      "${SDFTRACE_TEST_OUTPUT_DIR}/example-default.png" 0.5)
set_tests_properties(sdftrace.example.cxx PROPERTIES
  LABELS "examples;rendering" TIMEOUT 900
  PASS_REGULAR_EXPRESSION "DefaultScene: wrote .*example-default.png")
