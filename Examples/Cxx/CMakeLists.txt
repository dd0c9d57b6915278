# A program that uses SDFTrace through find_package, as any VTK application would:
#   cmake -S Examples/Cxx -B build-example -DSDFTrace_DIR=<build>/lib/cmake/SDFTrace
cmake_minimum_required(VERSION 3.16)
project(SDFTraceExamples C CXX)
set(CMAKE_CXX_STANDARD 17)

find_package(SDFTrace REQUIRED)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 InteractionStyle FiltersSources IOImage)

add_executable(DefaultScene DefaultScene.cxx)
target_link_libraries(DefaultScene PRIVATE SDFTrace::Core SDFTrace::Rendering ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS DefaultScene MODULES ${VTK_LIBRARIES})
