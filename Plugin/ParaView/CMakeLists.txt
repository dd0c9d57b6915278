# The SDFTrace ParaView plugin (built with SDFTRACE_ENABLE_PARAVIEW).
#
# Two VTK modules are built here like the project's other modules:
# - Representation/: SDFTrace::ParaView, the "SDF Surface" representation and its mapper;
# - Pipeline/: SDFTrace::ParaViewPipeline, pipeline forms (the SDF from an input) of the
#   sampler, mesher, mesh accuracy and OpenVDB writer of SDFTrace::Filters.
# SDFTrace/ is the plugin: its paraview.plugin and the server-manager XML. The plugin
# wraps these modules and SDFTrace::Filters for ParaView's client-server layer, so the
# XML proxies can create their classes.
#
# The module files are not named vtk.module: they are not modules of the top-level scan.
# The top-level CMakeLists.txt names them (sdftrace_paraview_module_files): the pipeline
# module's file is the one without the particle filter when SDFTRACE_ENABLE_PARTICLES is OFF.
vtk_module_scan(
  MODULE_FILES ${sdftrace_paraview_module_files}
  REQUEST_MODULES SDFTrace::ParaView SDFTrace::ParaViewPipeline
  PROVIDES_MODULES sdftrace_paraview_modules
  ENABLE_TESTS OFF)
vtk_module_build(
  MODULES ${sdftrace_paraview_modules}
  PACKAGE SDFTraceParaView
  INSTALL_EXPORT SDFTraceParaView
  CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/SDFTrace"
  VERSION "${PROJECT_VERSION}")

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/SDFTrace/paraview.plugin"
  ENABLE_BY_DEFAULT ON
  PROVIDES_PLUGINS sdftrace_plugins
  REQUIRES_MODULES sdftrace_plugin_required_modules)
foreach (_module IN LISTS sdftrace_plugin_required_modules)
  if (NOT TARGET "${_module}")
    message(FATAL_ERROR "The SDFTrace ParaView plugin needs the module ${_module}")
  endif ()
endforeach ()

# Installed where ParaView looks for plugins (lib/paraview-5.11/plugins/SDFTrace);
# in the build tree the plugin is lib/paraview-5.11/plugins/SDFTrace/SDFTrace.so.
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME "sdftrace.plugins.xml"
  PLUGINS ${sdftrace_plugins})

# Testing/ParaView finds the plugin as $<TARGET_FILE:SDFTrace>.
