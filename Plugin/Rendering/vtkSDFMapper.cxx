#include "vtkSDFMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFFieldDataPass.h"
#include "vtkSDFNode.h"
#include "vtkSDFProxyGeometry.h"
#include "vtkSDFRenderPasses.h"
#include "vtkSDFSceneShader.h"
#include "vtkScalarsToColors.h"
#include "vtkShaderProgram.h"
#include "vtk_glew.h"

#include "sdfCoverageImpl.h"
#include "sdfShadeImpl.h"
#include "sdfTraceDec.h"
#include "sdfTraceImpl.h"

#include <algorithm>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkSDFMapper);

namespace
{
double BoxDiagonal(const double b[6])
{
  return std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
}
}

//------------------------------------------------------------------------------
vtkSDFMapper::vtkSDFMapper()
{
  this->Proxy = vtkPolyData::New();
  this->SceneShader = vtkSDFSceneShader::New();
  this->MCVC = vtkMatrix4x4::New();
  this->VCMC = vtkMatrix4x4::New();
  // Model coordinates must reach the shader unshifted: the tracer works in them.
  this->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
  this->ScalarVisibilityOff();
  // The executive's input is always the pass, which ResolveInputAndTime updates; what is
  // drawn is always the proxy (RenderPieceStart).
  this->Static = 1;
  this->InputPass = vtkSDFFieldDataPass::New();
  this->Superclass::SetInputConnection(0, this->InputPass->GetOutputPort());
}

//------------------------------------------------------------------------------
vtkSDFMapper::~vtkSDFMapper()
{
  this->SetSDF(nullptr);
  this->SetColorSDF(nullptr);
  this->SceneShader->Delete();
  if (this->InputSDF)
  {
    this->InputSDF->Delete();
  }
  this->Proxy->Delete();
  this->InputPass->Delete();
  this->MCVC->Delete();
  this->VCMC->Delete();
}

vtkCxxSetObjectMacro(vtkSDFMapper, SDF, vtkSDFNode);
vtkCxxSetObjectMacro(vtkSDFMapper, ColorSDF, vtkSDFNode);

//------------------------------------------------------------------------------
int vtkSDFMapper::FillInputPortInformation(int port, vtkInformation* info)
{
  this->Superclass::FillInputPortInformation(port, info);
  // SetSDF alone is enough: the input is optional.
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::SetInputConnection(int port, vtkAlgorithmOutput* input)
{
  if (port != 0)
  {
    // Out of range: the superclass says so.
    this->Superclass::SetInputConnection(port, input);
    return;
  }
  if (input ==
    (this->InputPass->GetNumberOfInputConnections(0) ? this->InputPass->GetInputConnection(0, 0)
                                                     : nullptr))
  {
    return;
  }
  this->InputPass->SetInputConnection(0, input);
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFMapper::SetInputDataObject(int port, vtkDataObject* data)
{
  if (port != 0)
  {
    this->Superclass::SetInputDataObject(port, data);
    return;
  }
  // The pass makes the trivial producer (and keeps it when the data is the same).
  const vtkMTimeType before = this->InputPass->GetMTime();
  this->InputPass->SetInputDataObject(0, data);
  if (this->InputPass->GetMTime() != before)
  {
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkPolyData* vtkSDFMapper::GetSceneInput()
{
  return this->InputPass->GetNumberOfInputConnections(0) ? this->GetInput() : nullptr;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFMapper::GetEffectiveSDF()
{
  if (this->SDF)
  {
    return this->SDF;
  }
  vtkPolyData* input = this->GetSceneInput();
  if (!input)
  {
    return nullptr;
  }
  const std::string json = vtkSDFFieldData::GetSDFText(input);
  if (json.empty())
  {
    return nullptr;
  }
  vtkFieldData* fd = input->GetFieldData();
  const bool gridArrays = json.find("\"grid\"") != std::string::npos;
  if (json != this->InputSDFText || !this->InputSDF ||
    (gridArrays && fd->GetMTime() != this->InputSDFFieldTime))
  {
    std::string error;
    vtkSDFNode* node = vtkSDFFieldData::ReadNode(input, 0.0, error);
    if (!node)
    {
      vtkErrorMacro(<< "The input's SDF field is not a valid scene: " << error);
      return nullptr;
    }
    if (this->InputSDF)
    {
      this->InputSDF->Delete();
    }
    this->InputSDF = node;
    this->InputSDFText = json;
    this->InputSDFFieldTime = fd->GetMTime();
  }
  return this->InputSDF;
}

//------------------------------------------------------------------------------
bool vtkSDFMapper::ComputeSceneBounds(double b[6])
{
  this->Unbounded = false;
  vtkSDFNode* sdf = this->GetEffectiveSDF();
  if (!sdf)
  {
    return false;
  }
  sdf->SetTime(this->EffectiveTime);
  const bool userBox = this->ProxyBounds[0] <= this->ProxyBounds[1];
  if (!sdf->ComputeBounds(b))
  {
    if (userBox)
    {
      std::copy(this->ProxyBounds, this->ProxyBounds + 6, b);
      return b[2] <= b[3] && b[4] <= b[5];
    }
    // Traced to the far plane through a proxy covering the view (UpdateViewProxy); the
    // bounded part, if any, is what the camera frames.
    this->Unbounded = true;
    if (!sdf->ComputeFiniteBounds(b))
    {
      vtkMath::UninitializeBounds(b);
    }
    return true;
  }
  if (userBox)
  {
    // A user box also limits a bounded SDF (e.g. to cut a large scene).
    for (int i = 0; i < 3; ++i)
    {
      b[2 * i] = std::max(b[2 * i], this->ProxyBounds[2 * i]);
      b[2 * i + 1] = std::min(b[2 * i + 1], this->ProxyBounds[2 * i + 1]);
    }
  }
  return b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5];
}

//------------------------------------------------------------------------------
double* vtkSDFMapper::GetBounds()
{
  this->ResolveInputAndTime();
  if (!this->ComputeSceneBounds(this->Bounds))
  {
    vtkMath::UninitializeBounds(this->Bounds);
    // VTK's culler drops a prop without bounds before RenderPiece could say why nothing
    // is drawn: PrepareScene reports the cause (no SDF, invalid tree, empty) here.
    this->PrepareScene();
  }
  else if (this->Unbounded && !vtkMath::AreBoundsInitialized(this->Bounds))
  {
    // Nothing bounded to frame (a plane alone): no bounds, which VTK's camera reset
    // skips and its culler never culls.
    return nullptr;
  }
  return this->Bounds;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::ResolveInputAndTime()
{
  // Also without an input: the pass's output (no points, no cells) is what the
  // superclass's RenderPiece checks before it draws the proxy.
  this->InputPass->Update();
  vtkPolyData* input = this->GetSceneInput();
  // The input's time, when the SDF comes with it, so bounds, pictures and picks agree.
  this->EffectiveTime = this->Time;
  if (!this->SDF && input)
  {
    vtkSDFFieldData::GetTime(input, this->EffectiveTime);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFMapper::PrepareScene()
{
  this->ResolveInputAndTime();
  vtkSDFNode* sdf = this->GetEffectiveSDF();
  if (!sdf)
  {
    this->ReportError("No SDF to render: call SetSDF() or connect an input with an SDF field");
    return false;
  }
  std::string msg;
  if (!sdf->Validate(msg) || (this->ColorSDF && !this->ColorSDF->Validate(msg)))
  {
    this->ReportError("Invalid SDF: " + msg);
    return false;
  }
  if (this->ColorSDF)
  {
    this->ColorSDF->SetTime(this->EffectiveTime);
  }
  double b[6];
  if (!this->ComputeSceneBounds(b))
  {
    this->ReportError("The SDF is empty (its bounds are empty, or ProxyBounds leaves nothing "
                      "of it): nothing to trace");
    return false;
  }
  this->LastLipschitz = sdf->GetLipschitz();
  if (!(this->LastLipschitz > 0.0) || !std::isfinite(this->LastLipschitz))
  {
    this->ReportError("Invalid Lipschitz constant " + std::to_string(this->LastLipschitz));
    return false;
  }
  this->ReportedError.clear();
  if (this->Unbounded)
  {
    // The proxy and the box follow the camera (UpdateViewProxy); the scale of the shading
    // offsets is the bounded part's, or the view's when nothing is bounded.
    this->SceneScale = vtkMath::AreBoundsInitialized(b) ? BoxDiagonal(b) : 0.0;
    return true;
  }
  this->SceneScale = BoxDiagonal(b);
  // Pad so surfaces touching the bounds are not cut by the proxy box.
  double diag = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  double pad = 1e-3 * diag + 1e-6;
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] -= pad;
    b[2 * i + 1] += pad;
  }
  bool same = !this->ViewProxy;
  for (int i = 0; i < 6; ++i)
  {
    same = same && b[i] == this->SceneBounds[i];
  }
  if (!same || !this->Proxy->GetPoints())
  {
    this->ViewProxy = false;
    std::copy(b, b + 6, this->SceneBounds);
    vtkSDFProxyGeometry::MakeBox(b, this->Proxy);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::ReportError(const std::string& message)
{
  // GetBounds() and every frame ask again: a state that stays wrong is said once.
  if (message != this->ReportedError)
  {
    this->ReportedError = message;
    vtkErrorMacro(<< message);
  }
}

//------------------------------------------------------------------------------
void vtkSDFMapper::UpdateViewProxy(vtkRenderer* ren, vtkActor* actor)
{
  double box[6];
  vtkNew<vtkPolyData> quad;
  vtkSDFProxyGeometry::MakeViewQuad(ren, actor, quad, box);
  // The same view gives the same quad: replacing it anyway would re-upload the proxy's
  // buffers every frame.
  if (!this->ViewProxy || !std::equal(box, box + 6, this->SceneBounds))
  {
    this->Proxy->ShallowCopy(quad);
    if (box[0] <= box[1] && box[2] <= box[3] && box[4] <= box[5])
    {
      std::copy(box, box + 6, this->SceneBounds);
    }
  }
  if (this->SceneScale <= 0.0)
  {
    this->SceneScale = ren->GetActiveCamera()->GetDistance();
  }
  this->ViewProxy = true;
}

//------------------------------------------------------------------------------
bool vtkSDFMapper::CheckOpenGL(vtkRenderer* ren)
{
  if (!this->OpenGLChecked)
  {
    this->OpenGLChecked = true;
    GLint major = 0;
    GLint minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    this->OpenGLOK = major > 3 || (major == 3 && minor >= 2);
    if (!this->OpenGLOK)
    {
      vtkErrorMacro(<< "Sphere tracing needs OpenGL 3.2; the context offers " << major << "."
                    << minor);
    }
  }
  (void)ren;
  return this->OpenGLOK;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::RenderPiece(vtkRenderer* ren, vtkActor* actor)
{
  if (ren->GetRenderWindow()->CheckAbortStatus())
  {
    return;
  }
  if (!this->CheckOpenGL(ren) || !this->PrepareScene())
  {
    return;
  }
  if (this->Unbounded)
  {
    this->UpdateViewProxy(ren, actor);
  }
  // The superclass registers our graphics resources with the window and draws; the
  // geometry it draws is always the proxy (RenderPieceStart), the input (updated by
  // PrepareScene: the mapper is Static) carrying the scene only.
  this->Superclass::RenderPiece(ren, actor);
}

//------------------------------------------------------------------------------
void vtkSDFMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* actor)
{
  this->CurrentInput = this->Proxy;
  this->Superclass::RenderPieceStart(ren, actor);
  // A point selection draws a mesh's vertices as points; the proxy's corners are not the
  // surface, so the proxy is traced as in every other pass and selected by its pixels.
  this->PointPicking = false;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* actor)
{
  // Draw the back faces only: the ray then starts at the eye (or near plane) even when
  // the camera is inside the box.
  vtkOpenGLState* ostate = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  vtkOpenGLState::ScopedglEnableDisable cull(ostate, GL_CULL_FACE);
  if (this->ViewProxy)
  {
    // The view proxy is one quad near the far plane, seen from either side.
    ostate->vtkglDisable(GL_CULL_FACE);
  }
  else
  {
    ostate->vtkglEnable(GL_CULL_FACE);
  }
  ostate->vtkglCullFace(GL_FRONT);
  // One draw per surface layer the pass stage takes (one outside translucency passes).
  // The first draw builds the shader, which tells the stage.
  this->LayerFromBack = 0;
  this->LayerIndex = 0;
  this->Superclass::RenderPieceDraw(ren, actor);
  const auto layers = vtkSDFRenderPasses::GetLayers(this->LayerStage, ren);
  for (size_t i = 1; i < layers.size(); ++i)
  {
    this->LayerFromBack = layers[i].FromBack;
    this->LayerIndex = layers[i].Index;
    this->Superclass::RenderPieceDraw(ren, actor);
  }
  ostate->vtkglCullFace(GL_BACK);
  // Free the texture units the draws took.
  this->SceneShader->Deactivate();
}

//------------------------------------------------------------------------------
bool vtkSDFMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  // Emits the scene's GLSL only when the trees changed (PrepareScene validated them).
  this->SceneShader->SetInlineConstants(this->InlineConstants);
  this->SceneShader->Update(this->GetEffectiveSDF(), this->ColorSDF);
  // Always ask the superclass: it records the lighting complexity the shader is built
  // for, and skipping it on the first build left the first frame unlit.
  const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, actor);
  return rebuild || this->SceneShader->GetSourceVersion() != this->BuiltSourceVersion;
}

//------------------------------------------------------------------------------
void vtkSDFMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* actor)
{
  this->SceneSource = this->SceneShader->GetSource();
  if (!this->ColorSDF)
  {
    this->SceneSource += "float sdfColorField(vec3 p) { return 0.0; }\n";
  }
  this->BuiltSourceVersion = this->SceneShader->GetSourceVersion();

  std::string VS = shaders[vtkShader::Vertex]->GetSource();
  std::string FS = shaders[vtkShader::Fragment]->GetSource();

  // The tracer needs the fragment's view-coordinate position whatever the lighting.
  vtkShaderProgram::Substitute(VS, "//VTK::Camera::Dec",
    "uniform mat4 MCDCMatrix;\n"
    "uniform mat4 MCVCMatrix;");
  vtkShaderProgram::Substitute(VS, "//VTK::PositionVC::Dec", "out vec4 vertexVCVSOutput;");
  vtkShaderProgram::Substitute(VS, "//VTK::PositionVC::Impl",
    "vertexVCVSOutput = MCVCMatrix * vertexMC;\n"
    "  gl_Position = MCDCMatrix * vertexMC;\n");
  vtkShaderProgram::Substitute(FS, "//VTK::PositionVC::Dec", "in vec4 vertexVCVSOutput;");
  vtkShaderProgram::Substitute(FS, "//VTK::PositionVC::Impl", "vec4 vertexVC = vertexVCVSOutput;");
  // No derivatives are needed (the normal comes from the SDF) and they would follow a
  // discard.
  vtkShaderProgram::Substitute(FS, "//VTK::UniformFlow::Impl", "");

  // Multisample coverage writes gl_SampleMask, core in GLSL 4.00 and an extension of the
  // GLSL 1.50 VTK compiles; without it the fragment covers its pixel's samples as before.
  vtkShaderProgram::Substitute(FS, "//VTK::System::Dec",
    "//VTK::System::Dec\n"
    "#ifdef GL_ARB_sample_shading\n"
    "#extension GL_ARB_sample_shading : enable\n"
    "#define SDF_SAMPLE_MASK\n"
    "#endif\n");
  std::string dec = sdfTraceDec;
  vtkShaderProgram::Substitute(dec, "//SDF::Scene::Dec", this->SceneSource);
  vtkShaderProgram::Substitute(FS, "//VTK::Normal::Dec", dec);
  // The translucency passes' layer selection follows the tracer (vtkSDFRenderPasses).
  std::string trace = sdfTraceImpl;
  vtkShaderProgram::Substitute(trace, "//SDF::Coverage::Impl", sdfCoverageImpl);
  vtkShaderProgram::Substitute(FS, "//VTK::Depth::Impl", trace + "\n  //SDF::Layer::Impl\n");
  vtkShaderProgram::Substitute(FS, "//VTK::Normal::Impl", sdfShadeImpl);
  vtkShaderProgram::Substitute(FS, "//VTK::Light::Impl", "//VTK::Light::Impl\n  //SDF::AO::Impl\n");
  // Coincident-topology offsets would overwrite the traced depth.
  vtkShaderProgram::Substitute(FS, "//VTK::Coincident::Impl", "");

  shaders[vtkShader::Vertex]->SetSource(VS);
  shaders[vtkShader::Fragment]->SetSource(FS);
  this->Superclass::ReplaceShaderValues(shaders, ren, actor);

  // Soft shadows per light, where VTK's light code adds each light's contribution; the
  // original statements stay in place so vtkShadowMapPass can still find them.
  FS = shaders[vtkShader::Fragment]->GetSource();
  const bool positional = FS.find("vertLightDirectionVC") != std::string::npos;
  for (int i = 0; i < 64; ++i)
  {
    const std::string n = std::to_string(i);
    const std::string diffuse = "diffuse += (df * lightColor" + n + ");";
    if (FS.find(diffuse) == std::string::npos)
    {
      break;
    }
    const std::string toLight = positional ? "-vertLightDirectionVC" : "-lightDirectionVC" + n;
    const std::string dist = positional
      ? "(lightPositional" + n + " != 0 ? length(lightPositionVC" + n + " - vertexVC.xyz) : 1e30)"
      : "1e30";
    vtkShaderProgram::Substitute(FS, diffuse,
      "sdfShadowFactor = sdfShadowVC(sdfHitMC, sdfNormalMCv, sdfEpsMC, " + toLight + ", " + dist +
        ");\n    df *= sdfShadowFactor;\n    " + diffuse);
    const std::string specular = "specular += (sf * lightColor" + n + ");";
    vtkShaderProgram::Substitute(FS, specular, "sf *= sdfShadowFactor;\n    " + specular);
  }
  vtkShaderProgram::Substitute(FS, "//SDF::AO::Impl",
    "if (sdfAmbientOcclusion != 0) { gl_FragData[0].rgb *= sdfOcclusion(sdfHitMC, "
    "sdfNormalMCv); }");
  vtkSDFRenderPasses::SubstituteShadowMapDepth(FS);
  this->LayerStage = vtkSDFRenderPasses::GetTranslucencyStage(FS, actor);
  vtkSDFRenderPasses::SubstituteLayerCode(FS, this->LayerStage);
  shaders[vtkShader::Fragment]->SetSource(FS);
}

//------------------------------------------------------------------------------
void vtkSDFMapper::SetCameraShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetCameraShaderParameters(cellBO, ren, actor);
  vtkShaderProgram* program = cellBO.Program;
  vtkOpenGLCamera* cam = static_cast<vtkOpenGLCamera*>(ren->GetActiveCamera());
  vtkMatrix4x4* wcdc;
  vtkMatrix4x4* wcvc;
  vtkMatrix3x3* norms;
  vtkMatrix4x4* vcdc;
  cam->GetKeyMatrices(ren, wcvc, norms, vcdc, wcdc);
  // VTK keeps its key matrices transposed for OpenGL, hence the product order.
  if (!actor->GetIsIdentity())
  {
    vtkMatrix4x4* mcwc;
    vtkMatrix3x3* anorms;
    static_cast<vtkOpenGLActor*>(actor)->GetKeyMatrices(mcwc, anorms);
    vtkMatrix4x4::Multiply4x4(mcwc, wcvc, this->MCVC);
  }
  else
  {
    this->MCVC->DeepCopy(wcvc);
  }
  vtkMatrix4x4::Invert(this->MCVC, this->VCMC);
  program->SetUniformMatrix("sdfMCVC", this->MCVC);
  program->SetUniformMatrix("sdfVCMC", this->VCMC);
  program->SetUniformMatrix("sdfVCDC", vcdc);
  if (program->IsUniformUsed("cameraParallel"))
  {
    program->SetUniformi("cameraParallel", cam->GetParallelProjection());
  }

  int w, h, x, y;
  ren->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  h = std::max(h, 1);
  w = std::max(w, 1);
  double pixelConst = 0.0;
  double pixelSlope = 0.0;
  if (cam->GetParallelProjection())
  {
    pixelConst = 2.0 * cam->GetParallelScale() / h;
  }
  else
  {
    const double extent = cam->GetUseHorizontalViewAngle() ? w : h;
    pixelSlope = 2.0 * std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle()) / 2.0) / extent;
  }
  program->SetUniformf("sdfPixelConst", static_cast<float>(pixelConst * this->PixelTolerance));
  program->SetUniformf("sdfPixelSlope", static_cast<float>(pixelSlope * this->PixelTolerance));
  program->SetUniformf("sdfPixelTolerance", static_cast<float>(this->PixelTolerance));
  this->SetCoverageParameters(program, vcdc, w, h, x, y);
  program->SetUniformf("sdfNear", static_cast<float>(cam->GetClippingRange()[0]));
  program->SetUniformf("sdfFar", static_cast<float>(cam->GetClippingRange()[1]));
}

//------------------------------------------------------------------------------
void vtkSDFMapper::SetCoverageParameters(
  vtkShaderProgram* program, vtkMatrix4x4* vcdc, int w, int h, int x, int y)
{
  if (!program->IsUniformUsed("sdfSampleCount"))
  {
    return;
  }
  // The samples of the framebuffer drawn into now: the render window's multisampled one
  // in the opaque pass, a single-sample one in shadow-map, selection and peeling passes.
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  samples = this->MultisampleCoverage ? std::min<GLint>(samples, 16) : 0;
  float offsets[16][2] = {};
  for (GLint i = 0; i < samples; ++i)
  {
    GLfloat position[2] = { 0.5f, 0.5f };
    glGetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), position);
    offsets[i][0] = position[0] - 0.5f;
    offsets[i][1] = position[1] - 0.5f;
  }
  program->SetUniformi("sdfSampleCount", samples);
  program->SetUniform2fv("sdfSampleOffsets", 16, offsets);
  vtkNew<vtkMatrix4x4> dcvc;
  vtkMatrix4x4::Invert(vcdc, dcvc);
  program->SetUniformMatrix("sdfDCVC", dcvc);
  const float viewport[4] = { static_cast<float>(x), static_cast<float>(y), static_cast<float>(w),
    static_cast<float>(h) };
  program->SetUniform4f("sdfViewport", viewport);
}

//------------------------------------------------------------------------------
void vtkSDFMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* actor)
{
  this->Superclass::SetMapperShaderParameters(cellBO, ren, actor);
  vtkShaderProgram* program = cellBO.Program;

  if (!this->SceneShader->Bind(
        static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow()), program))
  {
    vtkErrorMacro(<< this->SceneShader->GetLastError());
  }
  const double* b = this->SceneBounds;
  const float lo[3] = { static_cast<float>(b[0]), static_cast<float>(b[2]),
    static_cast<float>(b[4]) };
  const float hi[3] = { static_cast<float>(b[1]), static_cast<float>(b[3]),
    static_cast<float>(b[5]) };
  program->SetUniform3f("sdfBoxMin", lo);
  program->SetUniform3f("sdfBoxMax", hi);
  program->SetUniformf("sdfInvLipschitz", static_cast<float>(1.0 / this->LastLipschitz));
  program->SetUniformi("sdfMaxSteps", this->MaximumSteps);
  // A shadow-map bake only needs the hit's depth: no soft shadows, no occlusion.
  const bool baking = vtkSDFRenderPasses::IsBakingShadowMap(actor);
  program->SetUniformi("sdfShadows", this->Shadows && !baking ? 1 : 0);
  program->SetUniformi("sdfShadowSteps", 64);
  program->SetUniformf("sdfShadowSoftness", static_cast<float>(this->ShadowSoftness));
  program->SetUniformi("sdfAmbientOcclusion", this->AmbientOcclusion && !baking ? 1 : 0);
  // Offsets and the occlusion reach follow the scene's size: the bounded part's when the
  // box is the view's.
  const double scale = this->SceneScale > 0.0 ? this->SceneScale : BoxDiagonal(b);
  program->SetUniformf("sdfSceneScale", static_cast<float>(scale));
  program->SetUniformf("sdfAOScale", static_cast<float>(this->AmbientOcclusionScale * scale));
  int mode = this->ColoringMode;
  if (mode == DISTANCE && !this->ColorSDF)
  {
    vtkWarningMacro(<< "DISTANCE colouring without a ColorSDF: using solid colour");
    mode = SOLID;
  }
  program->SetUniformi("sdfColorMode", mode);
  if (program->IsUniformUsed("sdfLayerIndex"))
  {
    program->SetUniformi("sdfLayerFromBack", this->LayerFromBack);
    program->SetUniformi("sdfLayerIndex", this->LayerIndex);
  }

  double range[2] = { this->ColorRange[0], this->ColorRange[1] };
  if (!(range[0] < range[1]))
  {
    range[0] = mode == STEPS ? 0.0 : -1.0;
    range[1] = mode == STEPS ? static_cast<double>(this->MaximumSteps) : 1.0;
  }
  const float frange[2] = { static_cast<float>(range[0]), static_cast<float>(range[1]) };
  program->SetUniform2f("sdfColorRange", frange);
  if (mode == STEPS || mode == DISTANCE)
  {
    vtkScalarsToColors* lut = this->GetLookupTable();
    // The mapper's default table (and a table the caller never built) holds no colours
    // until built; Build() leaves a built table or one given its values as it is.
    lut->Build();
    float table[64][3];
    // ColorRange maps onto the whole table, whatever range the table itself has (a
    // default vtkLookupTable spans [0, 1]: sampling it at step counts gave one colour).
    const double* lr = lut->GetRange();
    for (int i = 0; i < 64; ++i)
    {
      double rgb[3];
      lut->GetColor(lr[0] + (lr[1] - lr[0]) * i / 63.0, rgb);
      for (int c = 0; c < 3; ++c)
      {
        table[i][c] = static_cast<float>(rgb[c]);
      }
    }
    program->SetUniform3fv("sdfLUT", 64, table);
  }
}

//------------------------------------------------------------------------------
void vtkSDFMapper::ReleaseGraphicsResources(vtkWindow* win)
{
  this->SceneShader->ReleaseGraphicsResources(win);
  this->BuiltSourceVersion = 0;
  this->OpenGLChecked = false;
  this->Superclass::ReleaseGraphicsResources(win);
}

//------------------------------------------------------------------------------
void vtkSDFMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDF: " << this->SDF << "\n";
  os << indent << "ColorSDF: " << this->ColorSDF << "\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
  os << indent << "PixelTolerance: " << this->PixelTolerance << "\n";
  os << indent << "MultisampleCoverage: " << this->MultisampleCoverage << "\n";
  os << indent << "Shadows: " << this->Shadows << " (softness " << this->ShadowSoftness << ")\n";
  os << indent << "InlineConstants: " << this->InlineConstants << "\n";
  os << indent << "AmbientOcclusion: " << this->AmbientOcclusion << " (scale "
     << this->AmbientOcclusionScale << ")\n";
  os << indent << "ColoringMode: " << this->ColoringMode << "\n";
  os << indent << "ColorRange: " << this->ColorRange[0] << " " << this->ColorRange[1] << "\n";
  os << indent << "ProxyBounds: " << this->ProxyBounds[0] << " .. " << this->ProxyBounds[5] << "\n";
  os << indent << "LastLipschitz: " << this->LastLipschitz << "\n";
}
