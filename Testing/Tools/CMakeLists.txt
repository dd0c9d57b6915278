# Command-line tool tests: run the real binary, check its outputs with ParaView's VTK
# Python (/usr/bin/python3 imports vtkmodules next to ParaView).
add_test(NAME sdftrace.cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py"
    "$<TARGET_FILE:sdftrace>" "${SDFTRACE_TEST_OUTPUT_DIR}/cli" "${SDFTRACE_SCENES_DIR}")
set_tests_properties(sdftrace.cli PROPERTIES LABELS "tools;rendering" TIMEOUT 300)
