# Rendering tests: vtkSDFMapper in offscreen windows, label `rendering`. They need an
# OpenGL 3.2 context; with an X build of VTK run them under an X server, e.g.
#   xvfb-run -a -s "-screen 0 1024x768x24" ctest -L rendering
# Baselines: Testing/Baselines; SDFTRACE_UPDATE_BASELINES=1 rewrites them.
set(_sdftrace_render_libs
  SDFTrace::Rendering
  VTK::RenderingOpenGL2
  VTK::FiltersSources
  VTK::IOImage
  VTK::ImagingCore
  VTK::ImagingHybrid
  VTK::FiltersCore
  VTK::TestingRendering
  VTK::InteractionStyle)

# With X, each test process holds one X connection so that a server started without
# -noreset does not reset between windows (SDFXDisplay.h): the rendering and the particle
# tests link this library.
find_package(X11 QUIET)
add_library(sdftrace_test_xdisplay STATIC SDFXDisplay.cxx)
target_include_directories(sdftrace_test_xdisplay PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
if (X11_FOUND)
  target_link_libraries(sdftrace_test_xdisplay PRIVATE X11::X11)
  target_compile_definitions(sdftrace_test_xdisplay PRIVATE SDFTRACE_TEST_HAVE_X11)
endif ()

# One executable per area; CTest runs every test case in its own process.
foreach (_test
    TestSDFMapperDepth     # 1. depth buffer against the CPU tracer (SDFCPUTracer.h)
    TestSDFMapperImage     # 2-5. against mesh spheres and closed-form intersections
    TestSDFMapperBaselines # 6. baseline images through vtkTesting
    TestSDFMapperErrors    # 7. bad state
    TestSDFMapperUnbounded # planes and unions with them, without ProxyBounds
    TestSDFMapperShadowMap # vtkShadowMapPass with SDF and mesh casters and receivers
    TestSDFMapperPasses    # vtkSSAOPass, vtkToneMappingPass and FXAA with SDF actors
    TestSDFMapperMultisample # silhouettes cover samples as a mesh's do
    TestSDFMapperTranslucency # depth peeling and order-independent translucency
    TestSDFMapperCellPicker # vtkCellPicker and vtkPointPicker never see the proxy box
    TestSDFMapperShading   # soft shadows and ambient occlusion: none on convex objects
    TestSDFMapperColoring  # distance colouring, time, the scene through the input
    TestSDFMapperWideScenes # data-driven unions of thousands of spheres
    TestSDFSceneImporter   # scene files into a render window and back (importer, exporter)
    TestSDFScenePropsSource # a scene's props as a multiblock of meshes
    TestSDFPicker          # vtkSDFPicker: picks on the true surface, nearest of SDFs and meshes
    TestSDFSceneShader)    # vtkSDFSceneShader: what the GPU samples, what is uploaded when
  sdftrace_add_gtest(${_test} SOURCES ${_test}.cxx
    LIBRARIES ${_sdftrace_render_libs} sdftrace_test_xdisplay LABELS rendering)
  vtk_module_autoinit(TARGETS ${_test} MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)
endforeach ()
# The helper's probe draws and reads back with OpenGL itself.
target_link_libraries(TestSDFSceneShader PRIVATE VTK::glew VTK::opengl)
# The file-prop case writes its mesh with VTK's XML writer.
target_link_libraries(TestSDFScenePropsSource PRIVATE VTK::IOXML)
