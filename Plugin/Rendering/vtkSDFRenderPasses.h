/**
 * @class   vtkSDFRenderPasses
 * @brief   What vtkSDFMapper puts in place of the code VTK's render passes inject for a
 *          mesh: the shadow-map baker's depth, and a surface layer per draw for the
 *          translucency passes.
 *
 * A pass that draws the actor writes GLSL into its shader (vtkOpenGLRenderPass) that
 * reads the rasterized fragment; for an impostor that fragment is the proxy box's.
 *
 * - vtkShadowMapBakerPass stores gl_FragCoord's depth: it gets the traced hit's instead.
 * - Depth peeling (vtkDualDepthPeelingPass, vtkDepthPeelingPass) and
 *   vtkOrderIndependentTranslucentPass expect a mesh to give one fragment per surface
 *   layer under a pixel: a translucent sphere gives its front and its back. The tracer
 *   gives one fragment per draw, so the mapper draws once per layer a stage needs
 *   (GetLayers) and each draw selects one zero crossing of the ray (sdfSelectLayer in
 *   sdfTraceDec.glsl) within the depth range the stage is peeling. For dual depth peeling
 *   that is four draws a peel: the first and second crossings at or behind the peel's
 *   front depth and the last two at or before its back depth, which is every fragment
 *   VTK's peeling code uses (the peel's front and back layers, the nearest and farthest
 *   layers between). The order-independent pass blends every layer it is given: it gets
 *   up to 2 x vtkRenderer::GetMaximumNumberOfPeels() layers, one per draw.
 *
 * Input: the fragment shader after the passes' replacements, the actor and renderer.
 * Output: the substituted shader text, and the layers to draw.
 * Used by vtkSDFMapper; tests in Testing/Rendering/TestSDFMapperShadowMap.cxx and
 * Testing/Rendering/TestSDFMapperTranslucency.cxx.
 */
#ifndef vtkSDFRenderPasses_h
#define vtkSDFRenderPasses_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkObject.h"

#include <string> // std::string
#include <vector> // std::vector

class vtkActor;
class vtkRenderer;

class SDFTRACERENDERING_EXPORT vtkSDFRenderPasses : public vtkObject
{
public:
  static vtkSDFRenderPasses* New();
  vtkTypeMacro(vtkSDFRenderPasses, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The translucency pass and stage a shader is built for. */
  enum Stages
  {
    NO_LAYERS = 0,        ///< an opaque pass: the nearest crossing, as always
    DUAL_INITIALIZE = 1,  ///< vtkDualDepthPeelingPass finding the first depth range
    DUAL_PEEL = 2,        ///< vtkDualDepthPeelingPass peeling a front and a back layer
    DUAL_BLEND = 3,       ///< vtkDualDepthPeelingPass blending what the peels left
    PEEL = 4,             ///< vtkDepthPeelingPass (one layer a peel, front to back)
    ORDER_INDEPENDENT = 5 ///< vtkOrderIndependentTranslucentPass (every layer, any order)
  };

  /** The surface layer one draw selects: the Index-th crossing from the front or back. */
  struct Layer
  {
    int FromBack;
    int Index;
  };

  /** True while vtkShadowMapBakerPass renders the actor into a light's shadow map. */
  static bool IsBakingShadowMap(vtkActor* actor);

  /** The baker's light-space depth of gl_FragCoord becomes the traced hit's. */
  static void SubstituteShadowMapDepth(std::string& fragmentShader);

  /** The stage (Stages) a fragment shader was built for, from what the passes wrote. */
  static int GetTranslucencyStage(const std::string& fragmentShader, vtkActor* actor);

  /**
   * Fills the tags //SDF::Layer::Impl (after the tracer) and //SDF::LayerNormal::Impl
   * (after the normal) for the stage; NO_LAYERS leaves the traced hit as it is.
   */
  static void SubstituteLayerCode(std::string& fragmentShader, int stage);

  /** The layers the draws in `stage` select, one draw each; never empty. */
  static std::vector<Layer> GetLayers(int stage, vtkRenderer* ren);

protected:
  vtkSDFRenderPasses() = default;
  ~vtkSDFRenderPasses() override = default;

private:
  vtkSDFRenderPasses(const vtkSDFRenderPasses&) = delete;
  void operator=(const vtkSDFRenderPasses&) = delete;
};

#endif
