# The package's __init__.py, in the build tree (next to the wrapped modules) and installed.
set(SDFTRACE_PYTHON_MODULES)
foreach (_module IN LISTS sdftrace_modules)
  get_property(_library TARGET "${_module}" PROPERTY "INTERFACE_vtk_module_library_name")
  list(APPEND SDFTRACE_PYTHON_MODULES "${_library}")
endforeach ()
configure_file(__init__.py.in "${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}/sdftrace/__init__.py" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}/sdftrace/__init__.py"
  DESTINATION "${SDFTRACE_PYTHON_DESTINATION}/sdftrace")
# The ParaView helpers (sdftrace.apply_scene_view, sdftrace.show_scene): plain Python,
# imported from paraview.simple only when called.
configure_file(paraview_scene.py "${CMAKE_BINARY_DIR}/${SDFTRACE_PYTHON_DESTINATION}/sdftrace/paraview_scene.py" COPYONLY)
install(FILES paraview_scene.py DESTINATION "${SDFTRACE_PYTHON_DESTINATION}/sdftrace")
