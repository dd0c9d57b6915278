# The `sdftrace` Python package from the build tree, imported by /usr/bin/python3 next to
# ParaView's vtkmodules.
if (NOT SDFTRACE_ENABLE_PYTHON)
  return ()
endif ()

# A test NAME that runs Python on SCRIPT [ARGS...] with the built package on PYTHONPATH
# (plus ENVIRONMENT), labelled LABELS, passing on exit 0 or on PASS (a regular expression).
function (sdftrace_add_python_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PASS;TIMEOUT" "COMMAND;LABELS;ENVIRONMENT")
  add_test(NAME ${name} COMMAND "${Python3_EXECUTABLE}" ${arg_COMMAND})
  if (NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif ()
  set(environment "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}"
    ${arg_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES LABELS "${arg_LABELS}" TIMEOUT ${arg_TIMEOUT}
    ENVIRONMENT "${environment}")
  if (arg_PASS)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${arg_PASS}")
  endif ()
endfunction ()

sdftrace_add_python_test(sdftrace.python
  COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/test_python.py"
  LABELS python rendering
  ENVIRONMENT "SDFTRACE_SCENES_DIR=${SDFTRACE_SCENES_DIR}"
    "SDFTRACE_DISABLED_PARTS=${SDFTRACE_DISABLED_PARTS_ENV}")
sdftrace_add_python_test(sdftrace.python.example
  COMMAND "${PROJECT_SOURCE_DIR}/Examples/Python/sdf_beside_mesh.py"
    "${SDFTRACE_TEST_OUTPUT_DIR}/python-example.png"
  LABELS python rendering
  PASS "wrote .*python-example.png")
# The interactive example (Examples/Python/interactive_balls.py), driven by timer and key events.
if (SDFTRACE_ENABLE_PARTICLES)
  sdftrace_add_python_test(sdftrace.python.interactive_example
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/test_interactive_example.py"
      "${PROJECT_SOURCE_DIR}/Examples/Python/interactive_balls.py"
    LABELS python particles
    TIMEOUT 600
    PASS "interactive example: [0-9]+ ball pixels")
endif ()
# The marching-cubes comparison example (SDFTrace::Filters' mesher), its table checked.
if (SDFTRACE_ENABLE_FILTERS)
  sdftrace_add_python_test(sdftrace.python.compare_example
    COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/test_compare_example.py"
      "${PROJECT_SOURCE_DIR}/Examples/Python/compare_with_marching_cubes.py"
    LABELS python rendering)
endif ()
