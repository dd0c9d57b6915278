# The plugin proper: client-server wrapping of SDFTrace::ParaView (the representation)
# and SDFTrace::Filters (sources and filters), and the server-manager XML that makes
# them proxies. XML documentation is off: it needs Qt's help tools.
paraview_add_plugin(SDFTrace
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES SDFTrace::ParaView SDFTrace::Filters
  SERVER_MANAGER_XML
    SDFSources.xml
    SDFFilters.xml
    SDFRepresentation.xml
  XML_DOCUMENTATION OFF)
