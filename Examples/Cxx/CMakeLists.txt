# Programs that use SDFTrace through find_package, as any VTK application would:
#   cmake -S Examples/Cxx -B build-example -DSDFTrace_DIR=<build or prefix>/lib/cmake/SDFTrace
#   cmake --build build-example && (cd build-example && ctest)
# One program per component: DefaultScene (Rendering), MeshScene (Filters), DropBalls
# (Particles); InteractiveBalls (Rendering and Particles) is the interactive one. SDFTRACE_EXAMPLE_COMPONENTS picks them (all by default; ',' or ';' between).
# VTK comes with SDFTrace: its package finds the VTK it was built with.
cmake_minimum_required(VERSION 3.16)
project(SDFTraceExamples C CXX)
set(CMAKE_CXX_STANDARD 17)

set(SDFTRACE_EXAMPLE_COMPONENTS "Rendering,Filters,Particles" CACHE STRING
  "The SDFTrace components whose example programs are built")
string(REPLACE "," ";" _components "${SDFTRACE_EXAMPLE_COMPONENTS}")
find_package(SDFTrace REQUIRED COMPONENTS ${_components})
# Only for what the programs use of VTK themselves.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel FiltersCore FiltersSources IOImage InteractionStyle RenderingCore
  RenderingOpenGL2)

enable_testing()
set(SDFTRACE_EXAMPLE_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}" CACHE PATH
  "Where the examples' tests write their images")

if ("Rendering" IN_LIST _components)
  add_executable(DefaultScene DefaultScene.cxx)
  target_link_libraries(DefaultScene PRIVATE SDFTrace::Rendering
    VTK::FiltersSources VTK::IOImage VTK::InteractionStyle VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS DefaultScene MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  add_test(NAME DefaultScene
    COMMAND DefaultScene "${SDFTRACE_EXAMPLE_OUTPUT_DIR}/example-default.png" 0.5)
  set_tests_properties(DefaultScene PROPERTIES
    PASS_REGULAR_EXPRESSION "DefaultScene: wrote .*example-default.png")
endif ()

# The program <name>.cxx of SDFTrace::<component>, when that component is asked for: a test
# runs it with <argument>, and its output must match <expected>.
function (sdftrace_add_example name component argument expected)
  if ("${component}" IN_LIST _components)
    add_executable(${name} ${name}.cxx)
    target_link_libraries(${name} PRIVATE SDFTrace::${component} VTK::CommonDataModel)
    add_test(NAME ${name} COMMAND ${name} ${argument})
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  endif ()
endfunction ()
sdftrace_add_example(MeshScene Filters 32 "MeshScene: .* triangles")
sdftrace_add_example(DropBalls Particles 300 "DropBalls: 300 balls")

# The physics-then-render loop in a window (SDFBallsApp); its test fires 30 timer events.
if ("Rendering" IN_LIST _components AND "Particles" IN_LIST _components)
  add_executable(InteractiveBalls InteractiveBalls.cxx SDFBallsApp.cxx)
  target_link_libraries(InteractiveBalls PRIVATE SDFTrace::Rendering SDFTrace::Particles
    VTK::FiltersCore VTK::IOImage VTK::InteractionStyle VTK::RenderingOpenGL2)
  vtk_module_autoinit(TARGETS InteractiveBalls MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
  add_test(NAME InteractiveBalls COMMAND InteractiveBalls --offscreen --steps 30 --balls 300
    --png "${SDFTRACE_EXAMPLE_OUTPUT_DIR}/example-interactive.png")
  set_tests_properties(InteractiveBalls PROPERTIES
    PASS_REGULAR_EXPRESSION "InteractiveBalls: 30 steps, 300 balls")
endif ()
