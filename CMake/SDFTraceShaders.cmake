# sdftrace_embed_shaders(<target-var-prefix> FILES a.glsl b.glsl ...)
# Embeds each GLSL file as a C string named after the file (vtk_encode_string) and
# appends the generated sources to <prefix>_sources and headers to <prefix>_headers.
function (sdftrace_embed_shaders prefix)
  cmake_parse_arguments(PARSE_ARGV 1 _sdf "" "" "FILES")
  set(_sources)
  set(_headers)
  foreach (_file IN LISTS _sdf_FILES)
    get_filename_component(_name "${_file}" NAME_WE)
    vtk_encode_string(
      INPUT "${_file}"
      NAME "${_name}"
      HEADER_OUTPUT _header
      SOURCE_OUTPUT _source)
    list(APPEND _sources "${_source}")
    list(APPEND _headers "${_header}")
  endforeach ()
  set("${prefix}_sources" ${${prefix}_sources} ${_sources} PARENT_SCOPE)
  set("${prefix}_headers" ${${prefix}_headers} ${_headers} PARENT_SCOPE)
endfunction ()
