# The SDFTrace ParaView plugin (built with SDFTRACE_ENABLE_PARAVIEW).
#
# Representation/ is SDFTrace::ParaView, the "SDF Surface" representation and its mapper,
# built here like the project's other modules. SDFTrace/ is the plugin: its
# paraview.plugin and the server-manager XML. The plugin wraps that module and
# SDFTrace::Filters and SDFTrace::Particles for ParaView's client-server layer, so the XML
# proxies create the Filters and Particles classes directly.
#
# The module file is not named vtk.module: it is no module of the top-level scan. The
# top-level CMakeLists.txt names it (sdftrace_paraview_module_files).
vtk_module_scan(
  MODULE_FILES ${sdftrace_paraview_module_files}
  REQUEST_MODULES SDFTrace::ParaView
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
