# The plugin proper: client-server wrapping of SDFTrace::ParaView (the representation),
# SDFTrace::ParaViewPipeline, SDFTrace::Filters (sources and filters) and
# SDFTrace::Particles (SDF Particles), and the
# server-manager XML that makes them proxies. XML documentation is off: it needs Qt's
# help tools. The OpenVDB proxies are in their own file, used when OpenVDB is found.
set(_sdftrace_xml SDFSources.xml SDFFilters.xml SDFParticles.xml SDFRepresentation.xml)
if (SDFTRACE_HAVE_OPENVDB)
  list(APPEND _sdftrace_xml SDFOpenVDB.xml)
endif ()
paraview_add_plugin(SDFTrace
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SDFTrace::ParaView SDFTrace::ParaViewPipeline SDFTrace::Filters SDFTrace::Particles
  SERVER_MANAGER_XML ${_sdftrace_xml}
  XML_DOCUMENTATION OFF)
