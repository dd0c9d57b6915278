# The `sdftrace` Python package from the build tree, imported by /usr/bin/python3 next to
# ParaView's vtkmodules.
if (SDFTRACE_ENABLE_PYTHON)
  add_test(NAME sdftrace.python
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_python.py")
  set_tests_properties(sdftrace.python PROPERTIES
    LABELS "python;rendering" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION};SDFTRACE_SCENES_DIR=${SDFTRACE_SCENES_DIR};SDFTRACE_DISABLED_PARTS=${SDFTRACE_DISABLED_PARTS_ENV}")
  add_test(NAME sdftrace.python.example
    COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/Examples/Python/sdf_beside_mesh.py"
      "${SDFTRACE_TEST_OUTPUT_DIR}/python-example.png")
  set_tests_properties(sdftrace.python.example PROPERTIES
    LABELS "python;rendering" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}"
    PASS_REGULAR_EXPRESSION "wrote .*python-example.png")
endif ()
# The interactive example (Examples/Python/interactive_balls.py), driven by timer and key events.
if (SDFTRACE_ENABLE_PYTHON AND SDFTRACE_ENABLE_PARTICLES)
  add_test(NAME sdftrace.python.interactive_example
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_interactive_example.py"
      "${PROJECT_SOURCE_DIR}/Examples/Python/interactive_balls.py")
  set_tests_properties(sdftrace.python.interactive_example PROPERTIES
    LABELS "python;particles" TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}"
    PASS_REGULAR_EXPRESSION "interactive example: [0-9]+ ball pixels")
endif ()
# The marching-cubes comparison example (SDFTrace::Filters' mesher), its table checked.
if (SDFTRACE_ENABLE_PYTHON AND SDFTRACE_ENABLE_FILTERS)
  add_test(NAME sdftrace.python.compare_example
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/test_compare_example.py"
      "${PROJECT_SOURCE_DIR}/Examples/Python/compare_with_marching_cubes.py")
  set_tests_properties(sdftrace.python.compare_example PROPERTIES
    LABELS "python;rendering" TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}")
endif ()
