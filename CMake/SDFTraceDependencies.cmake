# Finds what the enabled parts of SDFTrace need (included by the top-level CMakeLists.txt
# after the options). A part that is ON and lacks something stops the configuration with
# a message naming it, its Debian 12 package and the option that turns the part off.
#
# In:  SDFTRACE_ENABLE_* (options), sdftrace_module_files, sdftrace_paraview_module_files,
#      sdftrace_tools_vtk_components, SDFTRACE_BUILD_TESTING.
# Out: ParaView (when SDFTRACE_ENABLE_PARAVIEW), VTK with the components the module files
#      and the tools name, glm::glm, NLOHMANN_JSON_INCLUDE_DIR, OpenVDB::openvdb,
#      Imath::Imath and TBB::tbb (when SDFTRACE_ENABLE_OPENVDB), Python3 (when
#      SDFTRACE_ENABLE_PYTHON, and its interpreter for the tests).

# sdftrace_dependency_error(<what is missing> <how to get it> <option>)
function (sdftrace_dependency_error what how option)
  message(FATAL_ERROR
    "SDFTrace: ${what}.\n${how}\n"
    "Or configure with -D${option}=OFF to build without it.")
endfunction ()

# --- Components, read from the module files of the enabled modules -------------------
set(_sdftrace_dependency_keys DEPENDS PRIVATE_DEPENDS OPTIONAL_DEPENDS)
if (SDFTRACE_BUILD_TESTING)
  list(APPEND _sdftrace_dependency_keys TEST_DEPENDS TEST_OPTIONAL_DEPENDS)
endif ()
sdftrace_module_file_dependencies(_sdftrace_vtk_components
  FILES ${sdftrace_module_files} ${sdftrace_paraview_module_files}
  PREFIX "VTK::" KEYS ${_sdftrace_dependency_keys})
list(APPEND _sdftrace_vtk_components ${sdftrace_tools_vtk_components})
list(REMOVE_DUPLICATES _sdftrace_vtk_components)
sdftrace_module_file_dependencies(_sdftrace_paraview_components
  FILES ${sdftrace_paraview_module_files}
  PREFIX "ParaView::" KEYS ${_sdftrace_dependency_keys})

# --- ParaView, which brings its VTK ------------------------------------------------
# ParaView's config finds the VTK it was built with (for Debian's paraview-dev, its own
# VTK 9.2 in lib/<arch>/cmake/paraview-5.11/vtk) and leaves VTK_DIR pointing at it.
if (SDFTRACE_ENABLE_PARAVIEW)
  find_package(ParaView 5.10 QUIET COMPONENTS ${_sdftrace_paraview_components})
  if (NOT ParaView_FOUND)
    sdftrace_dependency_error(
      "the ParaView plugin (SDFTRACE_ENABLE_PARAVIEW) needs ParaView >= 5.10 with its development files (components: ${_sdftrace_paraview_components}), not found${ParaView_NOT_FOUND_MESSAGE}"
      "On Debian 12 install paraview-dev and python3-paraview, and the Qt packages ParaView's CMake config looks for: qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev qtxmlpatterns5-dev-tools (scripts/install-deps.sh installs them all). For another ParaView set ParaView_DIR to its lib/cmake/paraview-<version> folder."
      SDFTRACE_ENABLE_PARAVIEW)
  endif ()
endif ()

# --- VTK ----------------------------------------------------------------------------
# ParaView's VTK when ParaView was found; otherwise the VTK that VTK_DIR or
# CMAKE_PREFIX_PATH names, then the standard places. Debian 12 has a VTK 9.2 CMake
# package only inside paraview-dev (libvtk9-dev cannot be installed beside
# python3-paraview), so ParaView's vtk/ folders under the system prefixes are searched last.
set(_sdftrace_vtk_search_paths)
foreach (_prefix IN LISTS CMAKE_SYSTEM_PREFIX_PATH)
  file(GLOB _sdftrace_paraview_vtk_dirs
    "${_prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-*/vtk"
    "${_prefix}/lib/cmake/paraview-*/vtk")
  list(APPEND _sdftrace_vtk_search_paths ${_sdftrace_paraview_vtk_dirs})
endforeach ()
find_package(VTK 9.1 QUIET
  COMPONENTS ${_sdftrace_vtk_components}
  PATHS ${_sdftrace_vtk_search_paths})
if (NOT VTK_DIR OR NOT EXISTS "${VTK_DIR}/vtkModule.cmake")
  message(FATAL_ERROR
    "SDFTrace: VTK >= 9.1 was not found.\n"
    "On Debian 12 install paraview-dev (it brings VTK 9.2; scripts/install-deps.sh "
    "installs it), or point VTK_DIR at the folder of a VTK build's vtk-config.cmake "
    "(e.g. <prefix>/lib/cmake/vtk-9.2), or add its prefix to CMAKE_PREFIX_PATH.")
endif ()
set(_sdftrace_vtk_missing)
foreach (_component IN LISTS _sdftrace_vtk_components)
  if (NOT TARGET "VTK::${_component}")
    list(APPEND _sdftrace_vtk_missing "VTK::${_component}")
  endif ()
endforeach ()
if (_sdftrace_vtk_missing OR NOT VTK_FOUND)
  message(FATAL_ERROR
    "SDFTrace: the VTK ${VTK_VERSION} in ${VTK_DIR} lacks modules the enabled parts of "
    "SDFTrace need: ${_sdftrace_vtk_missing}. ${VTK_NOT_FOUND_MESSAGE}\n"
    "Use a VTK built with them (Debian 12: paraview-dev's), or turn off the parts that "
    "need them (SDFTRACE_ENABLE_FILTERS, SDFTRACE_ENABLE_PARTICLES, "
    "SDFTRACE_ENABLE_PARAVIEW, SDFTRACE_BUILD_TESTING).")
endif ()

# sdftrace_find_header(<var> <header> <message>...): the folder holding <header> in the
# cache variable <var>, or a fatal error saying <message> (its parts joined).
function (sdftrace_find_header var header)
  find_path(${var} ${header} DOC "Folder holding ${header}")
  if (NOT ${var})
    string(CONCAT _why ${ARGN})
    message(FATAL_ERROR "${_why}")
  endif ()
endfunction ()

# --- GLM (header only; a public dependency of SDFTrace::Core: vtkSDFNode.h uses it) ----
find_package(glm CONFIG QUIET)
if (NOT TARGET glm::glm)
  sdftrace_find_header(GLM_INCLUDE_DIR glm/glm.hpp
    "SDFTrace: GLM (glm/glm.hpp) was not found: the shared GLSL/C++ definitions need "
    "it. On Debian 12 install libglm-dev; elsewhere set glm_DIR or GLM_INCLUDE_DIR.")
  add_library(glm::glm INTERFACE IMPORTED)
  set_target_properties(glm::glm PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${GLM_INCLUDE_DIR}")
endif ()

# --- nlohmann/json (header only, private to Core and Filters) ------------------------
sdftrace_find_header(NLOHMANN_JSON_INCLUDE_DIR nlohmann/json.hpp
  "SDFTrace: nlohmann/json (nlohmann/json.hpp) was not found: the JSON scenes need it. "
  "On Debian 12 install nlohmann-json3-dev; elsewhere set NLOHMANN_JSON_INCLUDE_DIR.")

# --- OpenVDB, for the level-set IO of SDFTrace::Filters -------------------------------
# OpenVDB ships no CMake package, only FindOpenVDB.cmake (Debian: in
# lib/<arch>/cmake/OpenVDB), which needs Boost.Iostreams, TBB and Imath and fails hard
# when one is missing: they are checked first, so that the message names them all.
if (SDFTRACE_ENABLE_OPENVDB)
  set(_sdftrace_openvdb_hints)
  foreach (_prefix IN LISTS OpenVDB_ROOT CMAKE_PREFIX_PATH CMAKE_SYSTEM_PREFIX_PATH)
    list(APPEND _sdftrace_openvdb_hints
      "${_prefix}/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/OpenVDB"
      "${_prefix}/lib/cmake/OpenVDB" "${_prefix}/lib64/cmake/OpenVDB")
  endforeach ()
  find_path(SDFTRACE_OPENVDB_MODULE_DIR FindOpenVDB.cmake
    HINTS ${CMAKE_MODULE_PATH}
    PATHS ${_sdftrace_openvdb_hints}
    NO_DEFAULT_PATH
    DOC "Folder holding OpenVDB's FindOpenVDB.cmake")
  set(_sdftrace_openvdb_missing)
  if (NOT SDFTRACE_OPENVDB_MODULE_DIR)
    list(APPEND _sdftrace_openvdb_missing "OpenVDB's FindOpenVDB.cmake (libopenvdb-dev)")
  endif ()
  find_package(Boost QUIET COMPONENTS iostreams)
  if (NOT Boost_FOUND)
    list(APPEND _sdftrace_openvdb_missing "Boost.Iostreams (libboost-iostreams-dev)")
  endif ()
  find_path(SDFTRACE_TBB_INCLUDE_DIR tbb/parallel_for.h DOC "Folder holding tbb/parallel_for.h")
  if (NOT SDFTRACE_TBB_INCLUDE_DIR)
    list(APPEND _sdftrace_openvdb_missing "TBB (libtbb-dev)")
  endif ()
  find_package(Imath CONFIG QUIET)
  if (NOT TARGET Imath::Imath)
    list(APPEND _sdftrace_openvdb_missing "Imath (libimath-dev)")
  endif ()
  if (NOT _sdftrace_openvdb_missing)
    list(APPEND CMAKE_MODULE_PATH "${SDFTRACE_OPENVDB_MODULE_DIR}")
    find_package(OpenVDB QUIET)
    if (NOT TARGET OpenVDB::openvdb)
      list(APPEND _sdftrace_openvdb_missing "OpenVDB (libopenvdb-dev)")
    endif ()
  endif ()
  if (_sdftrace_openvdb_missing)
    string(REPLACE ";" ", " _sdftrace_openvdb_missing "${_sdftrace_openvdb_missing}")
    sdftrace_dependency_error(
      "the OpenVDB level-set IO (SDFTRACE_ENABLE_OPENVDB) needs ${_sdftrace_openvdb_missing}, not found"
      "On Debian 12 install libopenvdb-dev libboost-iostreams-dev libtbb-dev libimath-dev (and libopenvdb-tools for the tests' vdb_print). For another OpenVDB set SDFTRACE_OPENVDB_MODULE_DIR to the folder of its FindOpenVDB.cmake, or OpenVDB_ROOT to its prefix."
      SDFTRACE_ENABLE_OPENVDB)
  endif ()
endif ()

# --- Python ---------------------------------------------------------------------------
# A VTK built with Python (ParaView's is) links some of its modules, VTK::ParallelCore
# among them, to Python3::Module, which only FindPython3 defines, and its config finds
# Python only when asked for the Python component: found here then, with or without the
# sdftrace package.
if (SDFTRACE_ENABLE_PYTHON AND NOT TARGET VTK::WrapPython)
  sdftrace_dependency_error(
    "the Python package (SDFTRACE_ENABLE_PYTHON) needs a VTK built with Python wrapping; the VTK in ${VTK_DIR} has none"
    "On Debian 12 use paraview-dev's VTK with python3-paraview installed; elsewhere a VTK configured with VTK_WRAP_PYTHON=ON."
    SDFTRACE_ENABLE_PYTHON)
endif ()
if (SDFTRACE_ENABLE_PYTHON OR (TARGET VTK::Python AND NOT TARGET Python3::Module))
  find_package(Python3 QUIET COMPONENTS Interpreter Development)
  if (NOT Python3_Interpreter_FOUND OR NOT Python3_Development_FOUND)
    set(_sdftrace_python_how
      "On Debian 12 install python3-dev (with ParaView, pass -DPython3_EXECUTABLE=/usr/bin/python3: that interpreter imports ParaView's vtkmodules).")
    if (SDFTRACE_ENABLE_PYTHON)
      sdftrace_dependency_error(
        "the Python package (SDFTRACE_ENABLE_PYTHON) needs Python 3 with its headers and library, not found"
        "${_sdftrace_python_how}" SDFTRACE_ENABLE_PYTHON)
    endif ()
    message(FATAL_ERROR
      "SDFTrace: the VTK in ${VTK_DIR} was built with Python and its targets need Python 3's "
      "headers and library, not found.\n${_sdftrace_python_how}")
  endif ()
endif ()
