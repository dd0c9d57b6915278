find_package(GTest QUIET)
if (NOT TARGET GTest::gtest OR NOT TARGET GTest::gtest_main)
  message(FATAL_ERROR
    "SDFTrace: the tests (SDFTRACE_BUILD_TESTING) need GoogleTest, not found.\n"
    "On Debian 12 install libgtest-dev; or configure with -DSDFTRACE_BUILD_TESTING=OFF.")
endif ()
include(GoogleTest)
# The Python-driven tests (command-line tool, ParaView's VTK) run the interpreter that
# imports vtkmodules (/usr/bin/python3 with ParaView), with or without SDFTRACE_ENABLE_PYTHON.
if (NOT Python3_Interpreter_FOUND)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif ()

# Where tests find baselines and scenes, and write what they render.
set(SDFTRACE_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set(SDFTRACE_SCENES_DIR "${PROJECT_SOURCE_DIR}/Examples/scenes")
set(SDFTRACE_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${SDFTRACE_TEST_OUTPUT_DIR}")

# The parts this build leaves out (SDFTRACE_ENABLE_*), for the test scripts that check
# everything is there: SDFTRACE_DISABLED_PARTS in their environment, e.g. "Filters;OpenVDB".
set(SDFTRACE_DISABLED_PARTS)
foreach (_part IN ITEMS Filters OpenVDB Particles ParaView Python)
  string(TOUPPER "${_part}" _option)
  if (NOT SDFTRACE_ENABLE_${_option})
    list(APPEND SDFTRACE_DISABLED_PARTS "${_part}")
  endif ()
endforeach ()
string(REPLACE ";" "," SDFTRACE_DISABLED_PARTS_ENV "${SDFTRACE_DISABLED_PARTS}")

# sdftrace_add_gtest(<name> SOURCES ... LIBRARIES ...): one executable, its tests
# registered one by one with CTest.
function (sdftrace_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 _t "" "" "SOURCES;LIBRARIES;LABELS")
  add_executable(${name} ${_t_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${_t_LIBRARIES})
  # The helpers every test folder shares (SDFTestOutput.h).
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/Core")
  target_compile_definitions(${name} PRIVATE
    "SDFTRACE_TEST_DATA_DIR=\"${SDFTRACE_TEST_DATA_DIR}\""
    "SDFTRACE_SCENES_DIR=\"${SDFTRACE_SCENES_DIR}\""
    "SDFTRACE_TEST_OUTPUT_DIR=\"${SDFTRACE_TEST_OUTPUT_DIR}\"")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${_t_LABELS}")
endfunction ()

# Each part's tests come with its option; Tools' and the Examples' tests adapt to the parts.
add_subdirectory(Core)
add_subdirectory(Rendering)
if (SDFTRACE_ENABLE_FILTERS)
  add_subdirectory(Filters)
endif ()
if (SDFTRACE_ENABLE_PARTICLES)
  add_subdirectory(Particles)
endif ()
add_subdirectory(Tools)
if (SDFTRACE_ENABLE_PYTHON)
  add_subdirectory(Python)
endif ()
add_subdirectory(Examples)
if (SDFTRACE_ENABLE_PARAVIEW)
  add_subdirectory(ParaView)
endif ()
add_subdirectory(Benchmarks)
