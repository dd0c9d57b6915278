find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests find baselines and scenes, and write what they render.
set(SDFTRACE_TEST_DATA_DIR "${PROJECT_SOURCE_DIR}/Testing/Baselines")
set(SDFTRACE_SCENES_DIR "${PROJECT_SOURCE_DIR}/Examples/scenes")
set(SDFTRACE_TEST_OUTPUT_DIR "${CMAKE_BINARY_DIR}/Testing/Temporary")
file(MAKE_DIRECTORY "${SDFTRACE_TEST_OUTPUT_DIR}")

# sdftrace_add_gtest(<name> SOURCES ... LIBRARIES ...): one executable, its tests
# registered one by one with CTest.
function (sdftrace_add_gtest name)
  cmake_parse_arguments(PARSE_ARGV 1 _t "" "" "SOURCES;LIBRARIES;LABELS")
  add_executable(${name} ${_t_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${_t_LIBRARIES})
  target_compile_definitions(${name} PRIVATE
    "SDFTRACE_TEST_DATA_DIR=\"${SDFTRACE_TEST_DATA_DIR}\""
    "SDFTRACE_SCENES_DIR=\"${SDFTRACE_SCENES_DIR}\""
    "SDFTRACE_TEST_OUTPUT_DIR=\"${SDFTRACE_TEST_OUTPUT_DIR}\"")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${_t_LABELS}")
endfunction ()

foreach (_dir Core Rendering Filters Particles Tools Python Examples ParaView Benchmarks)
  if (_dir STREQUAL "Filters" AND NOT TARGET SDFTrace::Filters)
    continue ()
  endif ()
  if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_dir}/CMakeLists.txt")
    add_subdirectory(${_dir})
  endif ()
endforeach ()
