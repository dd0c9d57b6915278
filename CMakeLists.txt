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
list(PREPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/CMake")
# Installed programs and plugins find the installed libraries under any prefix: from
# bin/, from lib/ itself, and from the ParaView plugin and Python package folders three
# levels below lib/ (lib/paraview-5.11/plugins/SDFTrace, lib/python3/dist-packages/sdftrace).
if (NOT DEFINED CMAKE_INSTALL_RPATH)
  file(RELATIVE_PATH _sdftrace_bin_to_lib "/prefix/${CMAKE_INSTALL_BINDIR}"
    "/prefix/${CMAKE_INSTALL_LIBDIR}")
  set(CMAKE_INSTALL_RPATH "\$ORIGIN" "\$ORIGIN/${_sdftrace_bin_to_lib}" "\$ORIGIN/../../..")
endif ()

# --- Options ------------------------------------------------------------------------
# Core (the node tree) and Rendering (the mapper) are always built; each other part has
# an option, ON by default. A part that is ON and misses a dependency stops the
# configuration naming it (CMake/SDFTraceDependencies.cmake); a part that is OFF takes
# its tests, benchmarks, tool commands, Python classes and ParaView proxies with it.
include(CMakeDependentOption)

option(BUILD_SHARED_LIBS "Build shared libraries" ON)
option(SDFTRACE_ENABLE_FILTERS
  "SDFTrace::Filters: SDF sources, CSG and transform filters, sampling, meshing, mesh accuracy" ON)
cmake_dependent_option(SDFTRACE_ENABLE_OPENVDB
  "OpenVDB level-set IO in SDFTrace::Filters (OpenVDB, Boost.Iostreams, TBB, Imath)" ON
  "SDFTRACE_ENABLE_FILTERS" OFF)
option(SDFTRACE_ENABLE_PARTICLES
  "SDFTrace::Particles: balls simulated against SDF scenes, on the GPU and the CPU" ON)
# The plugin's sources, sampling and meshing proxies and its representation's input are
# SDFTrace::Filters classes; its particle proxy comes with SDFTRACE_ENABLE_PARTICLES.
cmake_dependent_option(SDFTRACE_ENABLE_PARAVIEW
  "The ParaView plugin (ParaView >= 5.10; needs SDFTRACE_ENABLE_FILTERS)" ON
  "SDFTRACE_ENABLE_FILTERS" OFF)
option(SDFTRACE_ENABLE_PYTHON
  "The Python package sdftrace (VTK's wrapping of the modules; needs a VTK with Python)" ON)
option(SDFTRACE_BUILD_TESTING "Build the tests and benchmarks" ON)

# Renamed options: a value given under the old name (on the command line or left in an
# old cache) is carried over to the new one, once.
foreach (_sdftrace_rename IN ITEMS
    "SDFTRACE_USE_PARAVIEW:SDFTRACE_ENABLE_PARAVIEW"
    "SDFTRACE_WRAP_PYTHON:SDFTRACE_ENABLE_PYTHON")
  string(REPLACE ":" ";" _sdftrace_rename "${_sdftrace_rename}")
  list(GET _sdftrace_rename 0 _sdftrace_old)
  list(GET _sdftrace_rename 1 _sdftrace_new)
  if (DEFINED "${_sdftrace_old}")
    message(DEPRECATION
      "SDFTrace: ${_sdftrace_old} is renamed ${_sdftrace_new}; "
      "${_sdftrace_new} is set to ${${_sdftrace_old}} from it.")
    get_property(_sdftrace_help CACHE "${_sdftrace_new}" PROPERTY HELPSTRING)
    set("${_sdftrace_new}" "${${_sdftrace_old}}" CACHE BOOL "${_sdftrace_help}" FORCE)
    unset("${_sdftrace_old}" CACHE)
    unset("${_sdftrace_old}")
  endif ()
endforeach ()

# Older names of the same switches, still read by parts of the tree.
set(SDFTRACE_HAVE_OPENVDB "${SDFTRACE_ENABLE_OPENVDB}")
set(SDFTRACE_HAVE_PARAVIEW "${SDFTRACE_ENABLE_PARAVIEW}")

# --- Modules of this build ------------------------------------------------------------
set(sdftrace_module_files
  "${CMAKE_CURRENT_SOURCE_DIR}/Core/vtk.module"
  "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/Rendering/vtk.module")
if (SDFTRACE_ENABLE_FILTERS)
  list(APPEND sdftrace_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module")
endif ()
if (SDFTRACE_ENABLE_PARTICLES)
  list(APPEND sdftrace_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Particles/vtk.module")
endif ()
# The plugin's module (Plugin/ParaView/CMakeLists.txt scans it): the representation. The
# plugin's sources, filters and writer are the Filters and Particles classes themselves.
set(sdftrace_paraview_module_files)
if (SDFTRACE_ENABLE_PARAVIEW)
  list(APPEND sdftrace_paraview_module_files
    "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/ParaView/Representation/sdftrace-paraview.module")
endif ()
# The sdftrace tool (Tools/) is no module: the VTK modules it links, by the parts it has.
set(sdftrace_tools_vtk_components RenderingOpenGL2 InteractionStyle IOImage IOXML)
if (SDFTRACE_ENABLE_FILTERS)
  list(APPEND sdftrace_tools_vtk_components IOGeometry IOPLY FiltersCore ImagingCore vtksys)
endif ()

include(SDFTraceModuleFiles)
include(SDFTraceDependencies)

include("${VTK_DIR}/vtkEncodeString.cmake")
include(SDFTraceShaders)

# Which modules are built is decided by the options above only: the modules' own
# VTK_MODULE_ENABLE_* cache switches are hidden. TEST_DEPENDS are required with the tests.
set(sdftrace_request_modules)
foreach (_sdftrace_file IN LISTS sdftrace_module_files)
  sdftrace_module_file_dependencies(_sdftrace_name FILES "${_sdftrace_file}" PREFIX "" KEYS NAME)
  list(APPEND sdftrace_request_modules ${_sdftrace_name})
endforeach ()
set(_sdftrace_module_tests OFF)
if (SDFTRACE_BUILD_TESTING)
  set(_sdftrace_module_tests ON)
endif ()
vtk_module_scan(
  MODULE_FILES ${sdftrace_module_files}
  REQUEST_MODULES ${sdftrace_request_modules}
  PROVIDES_MODULES sdftrace_modules
  REQUIRES_MODULES sdftrace_required_modules
  HIDE_MODULES_FROM_CACHE ON
  ENABLE_TESTS "${_sdftrace_module_tests}")
foreach (_sdftrace_module IN LISTS sdftrace_required_modules)
  if (NOT TARGET "${_sdftrace_module}")
    message(FATAL_ERROR "SDFTrace: the module ${_sdftrace_module} is required but missing.")
  endif ()
endforeach ()
vtk_module_build(
  MODULES ${sdftrace_modules}
  INSTALL_EXPORT SDFTrace
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
  VERSION "${PROJECT_VERSION}"
  TEST_DIRECTORY_NAME "NONE")

# Python: the modules wrapped by VTK's own wrapper into the package `sdftrace`, which
# /usr/bin/python3 imports next to ParaView's vtkmodules.
set(SDFTRACE_PYTHON_DESTINATION "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages")
if (SDFTRACE_ENABLE_PYTHON)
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

add_subdirectory(Tools)

if (SDFTRACE_BUILD_TESTING)
  enable_testing()
  add_subdirectory(Testing)
endif ()

if (SDFTRACE_ENABLE_PARAVIEW)
  add_subdirectory(Plugin/ParaView)
endif ()

# find_package(SDFTrace) from the build tree and from an install.
include(SDFTracePackage)

set(_sdftrace_summary)
foreach (_sdftrace_part FILTERS OPENVDB PARTICLES PARAVIEW PYTHON)
  string(APPEND _sdftrace_summary " ${_sdftrace_part}=${SDFTRACE_ENABLE_${_sdftrace_part}}")
endforeach ()
message(STATUS "SDFTrace:${_sdftrace_summary} BUILD_TESTING=${SDFTRACE_BUILD_TESTING}")
message(STATUS "SDFTrace: VTK ${VTK_VERSION} from ${VTK_DIR}")
if (SDFTRACE_ENABLE_PARAVIEW)
  message(STATUS "SDFTrace: ParaView ${ParaView_VERSION} from ${ParaView_DIR}")
endif ()
