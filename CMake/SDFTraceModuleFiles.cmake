# Reads the dependencies out of module files (vtk.module, *.module) before VTK is found,
# so that the modules themselves say which VTK (and ParaView) components to look for:
# there is no second list to keep in step with them.
#
#   sdftrace_module_file_dependencies(<variable>
#     FILES <module file>...
#     PREFIX <namespace::>              e.g. VTK:: or SDFTrace::
#     KEYS <keyword>...)                e.g. DEPENDS PRIVATE_DEPENDS TEST_DEPENDS
#
# sets <variable> to the names (without the prefix), sorted and without duplicates, listed
# under any of KEYS in any of FILES. The file format is VTK's (vtkModule.cmake): keywords,
# each followed by its whitespace-separated values; '#' starts a comment.

set(_sdftrace_module_file_keywords
  NAME LIBRARY_NAME DESCRIPTION KIT GROUPS DEPENDS PRIVATE_DEPENDS OPTIONAL_DEPENDS
  ORDER_DEPENDS TEST_DEPENDS TEST_OPTIONAL_DEPENDS TEST_LABELS CONDITION IMPLEMENTS
  LICENSE_FILES EXCLUDE_WRAP IMPLEMENTABLE THIRD_PARTY)

function (sdftrace_module_file_dependencies output)
  cmake_parse_arguments(PARSE_ARGV 1 _smf "" "PREFIX" "FILES;KEYS")
  set(_found)
  string(LENGTH "${_smf_PREFIX}" _prefix_length)
  foreach (_file IN LISTS _smf_FILES)
    file(READ "${_file}" _text)
    string(REGEX REPLACE "#[^\n]*" "" _text "${_text}")
    string(REGEX REPLACE "[ \t\r\n]+" ";" _tokens "${_text}")
    set(_key "")
    foreach (_token IN LISTS _tokens)
      if (_token IN_LIST _sdftrace_module_file_keywords)
        set(_key "${_token}")
      elseif (_key IN_LIST _smf_KEYS)
        string(SUBSTRING "${_token}" 0 ${_prefix_length} _head)
        if ("${_head}" STREQUAL "${_smf_PREFIX}")
          string(SUBSTRING "${_token}" ${_prefix_length} -1 _name)
          list(APPEND _found "${_name}")
        endif ()
      endif ()
    endforeach ()
  endforeach ()
  if (_found)
    list(REMOVE_DUPLICATES _found)
    list(SORT _found)
  endif ()
  set("${output}" "${_found}" PARENT_SCOPE)
endfunction ()
