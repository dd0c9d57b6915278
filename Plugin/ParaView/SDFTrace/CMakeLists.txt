# The plugin proper: client-server wrapping of SDFTrace::ParaView (the representation),
# SDFTrace::Filters (sources, filters, the OpenVDB reader and writer),
# SDFTrace::Rendering (SDF Scene Props, the importer's props as data) and
# SDFTrace::Particles (SDF Particles), and the
# server-manager XML that makes them proxies. XML documentation is off: it needs Qt's
# help tools. The OpenVDB proxies are in their own file (SDFOpenVDB.xml, with
# SDFTRACE_ENABLE_OPENVDB), and so is the particle proxy (SDFParticles.xml, with
# SDFTRACE_ENABLE_PARTICLES).
# The primitives' source proxies are generated from their declarations (vtkSDFPrimitive)
# by sdftrace_primitive_proxies, so a new primitive needs no XML.
add_executable(sdftrace_primitive_proxies sdftrace_primitive_proxies.cxx)
target_link_libraries(sdftrace_primitive_proxies PRIVATE SDFTrace::Core)
set(_sdftrace_primitives_xml "${CMAKE_CURRENT_BINARY_DIR}/SDFPrimitives.xml")
add_custom_command(
  OUTPUT "${_sdftrace_primitives_xml}"
  COMMAND sdftrace_primitive_proxies "${_sdftrace_primitives_xml}"
  DEPENDS sdftrace_primitive_proxies
  COMMENT "Generating the primitives' ParaView proxies")
add_custom_target(sdftrace_primitive_proxies_xml DEPENDS "${_sdftrace_primitives_xml}")
set(_sdftrace_xml SDFSources.xml "${_sdftrace_primitives_xml}" SDFFilters.xml SDFParticles.xml
  SDFRepresentation.xml)
set(_sdftrace_plugin_modules SDFTrace::ParaView SDFTrace::Filters SDFTrace::Rendering)
if (SDFTRACE_ENABLE_OPENVDB)
  list(APPEND _sdftrace_xml SDFOpenVDB.xml)
endif ()
if (SDFTRACE_ENABLE_PARTICLES)
  list(APPEND _sdftrace_plugin_modules SDFTrace::Particles)
else ()
  list(REMOVE_ITEM _sdftrace_xml SDFParticles.xml)
endif ()
paraview_add_plugin(SDFTrace
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES ${_sdftrace_plugin_modules}
  SERVER_MANAGER_XML ${_sdftrace_xml}
  XML_DOCUMENTATION OFF)
