cmake_minimum_required(VERSION 3.16)
# MPI (pulled in by ParaView's config) needs C as well as C++.
project(SDFTrace VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# GCC keeps an exported function of a shared library from being inlined into its own
# callers (another library might replace it at load time). The nodes' batch loops call
# their own scalar formulas by qualified name and rely on that inlining.
if (CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-semantic-interposition>)
endif ()
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SDFTRACE_USE_PARAVIEW "Build the ParaView plugin when ParaView is found" ON)
option(SDFTRACE_BUILD_TESTING "Build the tests and benchmarks" ON)

# Prefer ParaView's VTK (Debian ships VTK 9.2 inside paraview-dev); the VTK modules
# themselves only need a plain VTK >= 9.1.
set(SDFTRACE_HAVE_PARAVIEW OFF)
if (SDFTRACE_USE_PARAVIEW)
  find_package(ParaView 5.10 QUIET)
  if (ParaView_FOUND)
    set(SDFTRACE_HAVE_PARAVIEW ON)
  endif ()
endif ()
set(_sdftrace_paraview_vtk "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11/vtk")
if (NOT VTK_DIR AND EXISTS "${_sdftrace_paraview_vtk}/vtk-config.cmake")
  set(VTK_DIR "${_sdftrace_paraview_vtk}")
endif ()
# Only the components the modules use, so a plain VTK build with them suffices.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonMath CommonMisc CommonTransforms CommonExecutionModel
  FiltersCore FiltersSources FiltersGeneral ImagingCore IOImage IOXML IOGeometry IOLegacy
  RenderingCore RenderingOpenGL2 InteractionStyle TestingRendering IOPLY IOGeometry FiltersModeling
  ImagingHybrid
  vtksys glew)
find_package(glm QUIET)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)

# OpenVDB (Debian's FindOpenVDB.cmake) for the level-set filters; without it the
# Filters module builds without them.
list(APPEND CMAKE_MODULE_PATH "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB")
find_package(OpenVDB QUIET)
find_package(Imath QUIET)
set(SDFTRACE_HAVE_OPENVDB OFF)
if (OpenVDB_FOUND AND Imath_FOUND)
  set(SDFTRACE_HAVE_OPENVDB ON)
endif ()
message(STATUS "SDFTrace: OpenVDB level sets: ${SDFTRACE_HAVE_OPENVDB}")
find_path(NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp REQUIRED)

message(STATUS "SDFTrace: VTK ${VTK_VERSION} from ${VTK_DIR}; ParaView plugin: ${SDFTRACE_HAVE_PARAVIEW}")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
include("${VTK_DIR}/vtkEncodeString.cmake")
include(SDFTraceShaders)

set(sdftrace_request_modules SDFTrace::Core SDFTrace::Rendering)
if (EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/Filters/Sampling.cmake")
  list(APPEND sdftrace_request_modules SDFTrace::Filters)
endif ()
list(APPEND sdftrace_request_modules SDFTrace::Particles)
vtk_module_find_modules(sdftrace_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Core"
  "${CMAKE_CURRENT_SOURCE_DIR}/Plugin" "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Particles")
vtk_module_scan(
  MODULE_FILES ${sdftrace_module_files}
  REQUEST_MODULES ${sdftrace_request_modules}
  PROVIDES_MODULES sdftrace_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${sdftrace_modules}
  INSTALL_EXPORT SDFTrace
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
  VERSION "${PROJECT_VERSION}")

# Python: the modules wrapped by VTK's own wrapper into the package `sdftrace`, which
# /usr/bin/python3 imports next to ParaView's vtkmodules.
option(SDFTRACE_WRAP_PYTHON "Wrap the modules for Python" ON)
set(SDFTRACE_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
if (SDFTRACE_WRAP_PYTHON AND TARGET VTK::WrapPython)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
  include("${VTK_DIR}/vtkModuleWrapPython.cmake")
  vtk_module_wrap_python(
    MODULES ${sdftrace_modules}
    TARGET SDFTrace::Python
    PYTHON_PACKAGE sdftrace
    MODULE_DESTINATION "${SDFTRACE_PYTHON_DESTINATION}"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
    INSTALL_HEADERS OFF
    BUILD_STATIC OFF
    INSTALL_EXPORT SDFTracePython)
  add_subdirectory(Python)
endif ()

# find_package(SDFTrace) from the build tree and from an install.
configure_file(CMake/SDFTraceConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace/SDFTraceConfig.cmake" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace/SDFTraceConfig.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace")

add_subdirectory(Tools)

if (SDFTRACE_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

if (SDFTRACE_HAVE_PARAVIEW)
  add_subdirectory(Plugin/ParaView)
endif ()
