# Command-line tool tests: run the real binary, check its outputs with ParaView's VTK
# Python (/usr/bin/python3 imports vtkmodules next to ParaView).
add_test(NAME sdftrace.cli
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py"
    "$<TARGET_FILE:sdftrace>" "${SDFTRACE_TEST_OUTPUT_DIR}/cli" "${SDFTRACE_SCENES_DIR}")
set_tests_properties(sdftrace.cli PROPERTIES LABELS "tools;rendering" TIMEOUT 300)

# The option parser of every command (help, refused options); renders nothing, so it
# needs no display. It is told which commands this build has.
get_property(_sdftrace_commands TARGET sdftrace_commands PROPERTY SDFTRACE_COMMANDS)
add_test(NAME sdftrace.cli.options
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_cli_options.py"
    "$<TARGET_FILE:sdftrace>" "${SDFTRACE_TEST_OUTPUT_DIR}/cli-options" ${_sdftrace_commands})
set_tests_properties(sdftrace.cli.options PROPERTIES LABELS "tools" TIMEOUT 120
  ENVIRONMENT "SDFTRACE_DISABLED_PARTS=${SDFTRACE_DISABLED_PARTS_ENV}")

# Faults and bad inputs of every command: a file-size limit (as a full disk), SIGTERM and
# SIGINT during a write, allocations too large, truncated and nonsense inputs. Renders
# nothing; told which commands this build has.
add_test(NAME sdftrace.cli.bad_inputs
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_bad_inputs.py"
    "$<TARGET_FILE:sdftrace>" "${SDFTRACE_TEST_OUTPUT_DIR}/cli-bad-inputs" ${_sdftrace_commands})
set_tests_properties(sdftrace.cli.bad_inputs PROPERTIES LABELS "tools" TIMEOUT 600)
