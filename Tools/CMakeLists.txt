add_executable(sdftrace sdftrace.cxx)
target_link_libraries(sdftrace PRIVATE
  SDFTrace::Core SDFTrace::Rendering
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::IOImage VTK::IOXML)
vtk_module_autoinit(TARGETS sdftrace MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
install(TARGETS sdftrace RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
