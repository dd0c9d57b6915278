#include "vtkSDFRenderPasses.h"

#include "vtkActor.h"
#include "vtkInformation.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOrderIndependentTranslucentPass.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShadowMapBakerPass.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFRenderPasses);

namespace
{
/** True when one of the render passes drawing the actor is a T. */
template <typename T>
bool HasPass(vtkActor* actor)
{
  vtkInformation* keys = actor ? actor->GetPropertyKeys() : nullptr;
  if (!keys || !keys->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return false;
  }
  const int n = keys->Length(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < n; ++i)
  {
    if (T::SafeDownCast(keys->Get(vtkOpenGLRenderPass::RenderPasses(), i)))
    {
      return true;
    }
  }
  return false;
}

bool Contains(const std::string& text, const char* part)
{
  return text.find(part) != std::string::npos;
}

/**
 * The GLSL that reads the depth range [sdfLayerLo, sdfLayerHi] a stage's draw selects
 * its layer in, from the textures the pass declared; the snap of sdfSelectPeelLayer; and
 * what a draw that finds no layer in the range does.
 */
struct StageCode
{
  const char* Range;
  const char* Snap;
  const char* NoLayer;
};

// Dual depth peeling keeps a peel's front and back depths as (-front, back).
const char* const PeelRange = R"(
  vec2 sdfPeelRange = texelFetch(lastDepthPeel, ivec2(gl_FragCoord.xy), 0).xy;
  float sdfLayerLo = -sdfPeelRange.x;
  float sdfLayerHi = sdfPeelRange.y;
)";

// 1e-6 of window depth: far below the separation of two layers worth telling apart, far
// above the last bits by which two stages' programs may trace the same crossing.
const char* const Snap = "1e-6";

StageCode GetStageCode(int stage)
{
  switch (stage)
  {
    case vtkSDFRenderPasses::DUAL_INITIALIZE:
      // Layers in front of the opaque geometry (-1 where there is none).
      return { R"(
  float sdfLayerLo = -1.0;
  float sdfLayerHi = texelFetch(opaqueDepth, ivec2(gl_FragCoord.xy), 0).y;
  sdfLayerHi = sdfLayerHi == -1.0 ? 2.0 : sdfLayerHi;
)",
        "0.0", "discard;" };
    case vtkSDFRenderPasses::DUAL_PEEL:
      // A fragment outside the peel still passes the front colour accumulated so far on
      // (VTK's peeling code writes it for every fragment): give it a depth out of range
      // rather than discarding it.
      return { PeelRange, Snap, "sdfLayer = vec2(sdfT, 2.0);" };
    case vtkSDFRenderPasses::DUAL_BLEND:
      return { PeelRange, Snap, "discard;" };
    case vtkSDFRenderPasses::PEEL:
      // The pass keeps what lies beyond the last peel's depth by more than 1e-7.
      return { R"(
  vec2 sdfPeelCoord = gl_FragCoord.xy / vpSize;
  float sdfLayerLo = texture2D(translucentZTexture, sdfPeelCoord).r + 2e-7;
  float sdfLayerHi = texture2D(opaqueZTexture, sdfPeelCoord).r;
)",
        "0.0", "discard;" };
    case vtkSDFRenderPasses::ORDER_INDEPENDENT:
      return { R"(
  float sdfLayerLo = -1.0;
  float sdfLayerHi = 2.0;
)",
        "0.0", "discard;" };
    default:
      return { nullptr, nullptr, nullptr };
  }
}

// After the range: the selected crossing becomes the fragment's hit and depth.
const char* const LayerHit = R"(
  sdfT = sdfLayer.x;
  sdfHitMC = sdfRayOriginMC + sdfT * sdfRayDirMC;
  sdfEpsMC = sdfEpsAt(sdfT, sdfMCPerVC);
  vertexVC = sdfMCVC * vec4(sdfHitMC, 1.0);
  sdfPosDC = sdfVCDC * vertexVC;
  sdfFragDepth = sdfLayer.y;
  gl_FragDepth = sdfFragDepth;
)";
}

//------------------------------------------------------------------------------
bool vtkSDFRenderPasses::IsBakingShadowMap(vtkActor* actor)
{
  return HasPass<vtkShadowMapBakerPass>(actor);
}

//------------------------------------------------------------------------------
void vtkSDFRenderPasses::SubstituteShadowMapDepth(std::string& fs)
{
  // vtkShadowMapBakerPass stores the light-space depth of gl_FragCoord, which is the
  // proxy box's fragment: give it the traced hit's instead (its window depth, and its clip
  // w, the eye depth of a perspective light), so the SDF casts its true shadow.
  vtkShaderProgram::Substitute(
    fs, "float ldepth =  gl_FragCoord.z;", "float ldepth = sdfFragDepth;");
  vtkShaderProgram::Substitute(
    fs, "ldepth =  (1.0/gl_FragCoord.w - nearZ)", "ldepth =  (sdfPosDC.w - nearZ)");
}

//------------------------------------------------------------------------------
int vtkSDFRenderPasses::GetTranslucencyStage(const std::string& fs, vtkActor* actor)
{
  // vtkDualDepthPeelingPass keeps its stage to itself; the textures each stage declares
  // name it (PostReplaceTranslucentShaderValues in VTK 9.2).
  if (Contains(fs, "uniform sampler2D lastFrontPeel;"))
  {
    return DUAL_PEEL;
  }
  if (Contains(fs, "uniform sampler2D opaqueDepth;"))
  {
    return DUAL_INITIALIZE;
  }
  if (Contains(fs, "uniform sampler2D lastDepthPeel;"))
  {
    return DUAL_BLEND;
  }
  if (Contains(fs, "uniform sampler2D translucentZTexture;"))
  {
    return PEEL;
  }
  if (HasPass<vtkOrderIndependentTranslucentPass>(actor))
  {
    return ORDER_INDEPENDENT;
  }
  return NO_LAYERS;
}

//------------------------------------------------------------------------------
void vtkSDFRenderPasses::SubstituteLayerCode(std::string& fs, int stage)
{
  const StageCode code = GetStageCode(stage);
  if (!code.Range)
  {
    vtkShaderProgram::Substitute(fs, "//SDF::Layer::Impl", "");
    vtkShaderProgram::Substitute(fs, "//SDF::LayerNormal::Impl", "");
    return;
  }
  const std::string impl = std::string(code.Range) +
    "  vec2 sdfLayer = sdfSelectPeelLayer(sdfRayOriginMC, sdfRayDirMC, sdfT, sdfBox.y,\n"
    "    sdfMCPerVC, sdfLayerLo, sdfLayerHi, " +
    code.Snap + ");\n  if (sdfLayer.x < 0.0)\n  {\n    " + code.NoLayer + "\n  }" + LayerHit;
  vtkShaderProgram::Substitute(fs, "//SDF::Layer::Impl", impl);
  vtkShaderProgram::Substitute(
    fs, "//SDF::LayerNormal::Impl", R"(if (dot(normalVCVSOutput, sdfRayDirVC) > 0.0)
  {
    normalVCVSOutput = -normalVCVSOutput;
  })");
}

//------------------------------------------------------------------------------
std::vector<vtkSDFRenderPasses::Layer> vtkSDFRenderPasses::GetLayers(int stage, vtkRenderer* ren)
{
  switch (stage)
  {
    case DUAL_INITIALIZE:
      // The nearest layer and the farthest in front of the opaque geometry.
      return { { 0, 0 }, { 1, 0 } };
    case DUAL_PEEL:
      return { { 0, 0 }, { 0, 1 }, { 1, 0 }, { 1, 1 } };
    case ORDER_INDEPENDENT:
    {
      const int n = 2 * std::max(1, ren ? ren->GetMaximumNumberOfPeels() : 4);
      std::vector<Layer> layers;
      for (int i = 0; i < n; ++i)
      {
        layers.push_back({ 0, i });
      }
      return layers;
    }
    default:
      return { { 0, 0 } };
  }
}

//------------------------------------------------------------------------------
void vtkSDFRenderPasses::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
