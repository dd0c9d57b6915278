# The package configuration, SDFTraceConfig.cmake, in the build tree
# (<build>/lib/cmake/SDFTrace, next to the targets files vtk_module_build writes there) and
# installed (<prefix>/lib/cmake/SDFTrace). Included by the top-level CMakeLists.txt last.
#
# Each exported module is a component named after it (SDFTrace::Filters: Filters). For
# each one the configuration learns, from its module file, the other components it needs
# and the VTK and ParaView components of its DEPENDS and PRIVATE_DEPENDS (the private ones
# too: a static build's targets link them), and it finds them, plus GLM (public in Core)
# and OpenVDB, Imath and TBB (Filters, when built with OpenVDB).
include(CMakePackageConfigHelpers)

set(_sdftrace_package_dir "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace")
set(SDFTRACE_CONFIG_COMPONENTS "")
set(SDFTRACE_CONFIG_MODULES "")
foreach (_sdftrace_file IN LISTS sdftrace_module_files sdftrace_paraview_module_files)
  sdftrace_module_file_dependencies(_sdftrace_name FILES "${_sdftrace_file}" PREFIX "SDFTrace::" KEYS NAME)
  foreach (_sdftrace_kind IN ITEMS SDFTrace VTK ParaView)
    sdftrace_module_file_dependencies(_sdftrace_${_sdftrace_kind}
      FILES "${_sdftrace_file}" PREFIX "${_sdftrace_kind}::"
      KEYS DEPENDS PRIVATE_DEPENDS OPTIONAL_DEPENDS)
  endforeach ()
  # An optional dependency counts only where it is built.
  set(_sdftrace_built)
  foreach (_sdftrace_depend IN LISTS _sdftrace_SDFTrace)
    if (TARGET "SDFTrace::${_sdftrace_depend}")
      list(APPEND _sdftrace_built "${_sdftrace_depend}")
    endif ()
  endforeach ()
  list(APPEND SDFTRACE_CONFIG_MODULES "${_sdftrace_name}")
  string(APPEND SDFTRACE_CONFIG_COMPONENTS
    "set(_SDFTrace_${_sdftrace_name}_components \"${_sdftrace_built}\")\n"
    "set(_SDFTrace_${_sdftrace_name}_vtk \"${_sdftrace_VTK}\")\n"
    "set(_SDFTrace_${_sdftrace_name}_paraview \"${_sdftrace_ParaView}\")\n")
endforeach ()
set(SDFTRACE_CONFIG_PARAVIEW_MODULES "")
foreach (_sdftrace_file IN LISTS sdftrace_paraview_module_files)
  sdftrace_module_file_dependencies(_sdftrace_name FILES "${_sdftrace_file}" PREFIX "SDFTrace::" KEYS NAME)
  list(APPEND SDFTRACE_CONFIG_PARAVIEW_MODULES "${_sdftrace_name}")
endforeach ()

# Where this build found its dependencies: search hints for the consumer, who may still
# point VTK_DIR, ParaView_DIR, glm_DIR or OpenVDB_ROOT elsewhere.
set(SDFTRACE_CONFIG_VTK_VERSION "${VTK_VERSION_MAJOR}.${VTK_VERSION_MINOR}")
# A VTK built with Python links Python3::Module from some modules; its own config finds
# Python for that when asked for its Python component.
set(SDFTRACE_CONFIG_VTK_PYTHON OFF)
if (TARGET VTK::Python)
  set(SDFTRACE_CONFIG_VTK_PYTHON ON)
endif ()
set(SDFTRACE_CONFIG_GLM_DIR "")
if (glm_DIR)
  set(SDFTRACE_CONFIG_GLM_DIR "${glm_DIR}")
endif ()
get_target_property(SDFTRACE_CONFIG_GLM_INCLUDE_DIR glm::glm INTERFACE_INCLUDE_DIRECTORIES)

configure_file("${CMAKE_CURRENT_LIST_DIR}/SDFTraceConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${_sdftrace_package_dir}/SDFTraceConfig.cmake" @ONLY)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${_sdftrace_package_dir}/SDFTraceConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)
install(
  FILES
    "${CMAKE_BINARY_DIR}/${_sdftrace_package_dir}/SDFTraceConfig.cmake"
    "${CMAKE_BINARY_DIR}/${_sdftrace_package_dir}/SDFTraceConfigVersion.cmake"
  DESTINATION "${_sdftrace_package_dir}")
