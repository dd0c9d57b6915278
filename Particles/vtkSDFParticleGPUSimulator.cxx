#include "vtkSDFParticleGPUSimulator.h"

#include "vtkAutoInit.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderWindow.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleGPUCollisions.h"
#include "vtkSDFSceneShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "sdfParticlePassFS.h"
#include "sdfParticleStep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <utility>

// vtkRenderWindow::New() must give an OpenGL window even in a program that did not
// initialise the OpenGL2 factory itself (a plain pipeline, a Python script).
VTK_MODULE_INIT(vtkRenderingOpenGL2);

vtkStandardNewMacro(vtkSDFParticleGPUSimulator);

namespace
{
// The texel of each ball: balls sorted along a Morton curve of their centres fill the
// texture 4 x 4 texels at a time. llvmpipe shades such a block in SIMD lanes, paying for
// the slowest ball of the block; neighbours in space mostly are in contact, or free,
// together, so far fewer blocks need the full step than in the balls' own order.
void ComputeTexels(
  const sdftrace::particles::State& state, int w, int h, std::vector<vtkIdType>& texels)
{
  const vtkIdType n = state.GetNumberOfBalls();
  const float* pr = state.PositionRadius.data();
  double lo[3] = { 0.0, 0.0, 0.0 };
  double hi[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      const double x = pr[4 * i + c];
      lo[c] = (i == 0 || x < lo[c]) ? x : lo[c];
      hi[c] = (i == 0 || x > hi[c]) ? x : hi[c];
    }
  }
  std::vector<std::pair<uint32_t, vtkIdType>> keys(static_cast<size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    keys[static_cast<size_t>(i)] = { sdftrace::particles::MortonCode(pr + 4 * i, lo, hi), i };
  }
  std::sort(keys.begin(), keys.end());
  texels.assign(static_cast<size_t>(n), 0);
  size_t rank = 0;
  for (int by = 0; by < h && rank < keys.size(); by += 4)
  {
    for (int bx = 0; bx < w && rank < keys.size(); bx += 4)
    {
      for (int y = by; y < std::min(by + 4, h) && rank < keys.size(); ++y)
      {
        for (int x = bx; x < std::min(bx + 4, w) && rank < keys.size(); ++x)
        {
          texels[static_cast<size_t>(keys[rank++].second)] = static_cast<vtkIdType>(y) * w + x;
        }
      }
    }
  }
}
}

//------------------------------------------------------------------------------
vtkSDFParticleGPUSimulator::vtkSDFParticleGPUSimulator()
  : Collisions(new vtkSDFParticleGPUCollisions)
{
  this->SceneShader = vtkSDFSceneShader::New();
  // The step runs every frame and the scene is edited rarely: constants folded into the
  // shader (see BuildProgram) make each evaluation cheaper.
  this->SceneShader->InlineConstantsOn();
}

//------------------------------------------------------------------------------
vtkSDFParticleGPUSimulator::~vtkSDFParticleGPUSimulator()
{
  this->ReleaseGraphicsResources();
  this->SetRenderWindow(nullptr);
  this->SceneShader->Delete();
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUSimulator::SetRenderWindow(vtkRenderWindow* win)
{
  if (win == this->RenderWindow)
  {
    return;
  }
  this->ReleaseGraphicsResources();
  if (this->RenderWindow)
  {
    if (this->OwnsWindow)
    {
      this->RenderWindow->Finalize();
    }
    this->RenderWindow->UnRegister(this);
  }
  this->RenderWindow = win;
  this->OwnsWindow = false;
  this->ContextChecked = false;
  if (win)
  {
    win->Register(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkSDFParticleGPUSimulator::GetRenderWindow()
{
  return this->RenderWindow;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::Initialize()
{
  if (!this->RenderWindow)
  {
    // Through the factory, so a VTK built for EGL or OSMesa gets its headless window.
    vtkRenderWindow* win = vtkRenderWindow::New();
    win->SetOffScreenRendering(1);
    win->SetMultiSamples(0);
    win->SetSize(1, 1);
    this->SetRenderWindow(win);
    win->Delete();
    this->OwnsWindow = true;
  }
  if (this->ContextChecked)
  {
    if (this->ContextOK)
    {
      this->RenderWindow->MakeCurrent();
    }
    return this->ContextOK;
  }
  this->ContextChecked = true;
  this->ContextOK = false;
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(this->RenderWindow);
  if (!win)
  {
    return this->Fail(
      "The GPU path needs an OpenGL render window, not a ", this->RenderWindow->GetClassName());
  }
  // An X window without a display aborts the process inside VTK: refuse first.
  if (win->IsA("vtkXOpenGLRenderWindow"))
  {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display)
    {
      return this->Fail("The GPU path needs an X display here (DISPLAY is not set): run under "
                        "xvfb-run, or turn UseGPU off for the CPU reference");
    }
  }
  win->Initialize();
  win->MakeCurrent();
  GLint major = 0;
  GLint minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 2))
  {
    return this->Fail(
      "The GPU particle path needs OpenGL 3.2; the context offers ", major, ".", minor);
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  GLint maxDraw = 0;
  glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDraw);
  if (maxSize < 1 || maxDraw < 2)
  {
    return this->Fail("The context cannot hold the particle textures (max texture size ", maxSize,
      ", draw buffers ", maxDraw, ")");
  }
  this->ContextTextureSize = maxSize;
  this->ContextOK = true;
  return true;
}

//------------------------------------------------------------------------------
int vtkSDFParticleGPUSimulator::GetEffectiveTextureSize()
{
  int size = this->ContextTextureSize;
  if (this->MaximumTextureSize > 0)
  {
    size = size > 0 ? std::min(size, this->MaximumTextureSize) : this->MaximumTextureSize;
  }
  return size;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::ComputeTextureSize(
  vtkIdType n, int& width, int& height, std::string& msg)
{
  const long long side = this->GetEffectiveTextureSize();
  if (side < 1)
  {
    msg = "the texture limit is unknown (no OpenGL context)";
    return false;
  }
  const long long count = std::max<long long>(n, 1);
  // Square-ish, so neither side reaches the limit before the area does.
  long long w = static_cast<long long>(std::ceil(std::sqrt(static_cast<double>(count))));
  w = std::min(std::max<long long>(w, 1), side);
  const long long h = (count + w - 1) / w;
  if (h > side)
  {
    std::ostringstream s;
    s << n << " balls do not fit the particle textures: at most " << side << " x " << side << " = "
      << side * side << " balls (one per texel; GL_MAX_TEXTURE_SIZE " << this->ContextTextureSize
      << ")";
    msg = s.str();
    return false;
  }
  width = static_cast<int>(w);
  height = static_cast<int>(h);
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::SetState(const sdftrace::particles::State& state)
{
  if (!this->Initialize())
  {
    return false;
  }
  auto* win = static_cast<vtkOpenGLRenderWindow*>(this->RenderWindow);
  const vtkIdType n = state.GetNumberOfBalls();
  int w = 0;
  int h = 0;
  std::string msg;
  if (!this->ComputeTextureSize(n, w, h, msg))
  {
    return this->Fail(msg);
  }
  // Padded to the whole texture; radius 0 marks the unused texels, which the step skips.
  // Balls close in space go to the same 4 x 4 texel blocks (see ComputeTexels).
  const size_t texels = static_cast<size_t>(w) * static_cast<size_t>(h);
  ComputeTexels(state, w, h, this->Texels);
  this->LargestRadius = 0.0f;
  for (vtkIdType i = 0; i < n; ++i)
  {
    this->LargestRadius = std::max(this->LargestRadius, state.PositionRadius[4 * i + 3]);
  }
  std::vector<float> pr(texels * 4, 0.0f);
  std::vector<float> vs(texels * 4, 0.0f);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const size_t t = static_cast<size_t>(this->Texels[static_cast<size_t>(i)]);
    std::copy_n(state.PositionRadius.begin() + 4 * i, 4, pr.begin() + 4 * t);
    std::copy_n(state.VelocitySpare.begin() + 4 * i, 4, vs.begin() + 4 * t);
  }

  float* data[2] = { pr.data(), vs.data() };
  for (int set = 0; set < 2; ++set)
  {
    for (int i = 0; i < 2; ++i)
    {
      vtkTextureObject*& t = this->Textures[set][i];
      if (!t)
      {
        t = vtkTextureObject::New();
      }
      t->SetContext(win);
      t->SetInternalFormat(GL_RGBA32F);
      t->SetFormat(GL_RGBA);
      t->SetDataType(GL_FLOAT);
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
      // Set 0 starts with the balls; set 1 is written by the first step.
      const bool ok = set == 0 ? t->Create2DFromRaw(static_cast<unsigned int>(w),
                                   static_cast<unsigned int>(h), 4, VTK_FLOAT, data[i])
                               : t->Create2D(static_cast<unsigned int>(w),
                                   static_cast<unsigned int>(h), 4, VTK_FLOAT, false);
      if (!ok)
      {
        return this->Fail("Could not create a ", w, " x ", h, " RGBA32F particle texture");
      }
    }
  }

  vtkOpenGLState* ostate = win->GetState();
  ostate->PushFramebufferBindings();
  bool complete = true;
  for (int set = 0; set < 2 && complete; ++set)
  {
    vtkOpenGLFramebufferObject*& fbo = this->Framebuffers[set];
    if (!fbo)
    {
      fbo = vtkOpenGLFramebufferObject::New();
    }
    fbo->SetContext(win);
    fbo->Bind();
    fbo->AddColorAttachment(0, this->Textures[set][0]);
    fbo->AddColorAttachment(1, this->Textures[set][1]);
    // Marks the balls the free pass finished (see sdfParticlePassFS.glsl).
    fbo->AddDepthAttachment();
    fbo->ActivateDrawBuffers(2);
    const char* desc = nullptr;
    if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(
          vtkOpenGLFramebufferObject::GetDrawMode(), desc))
    {
      this->Fail("The particle framebuffer is incomplete: ", (desc ? desc : "?"));
      complete = false;
    }
  }
  ostate->PopFramebufferBindings();
  if (!complete)
  {
    return false;
  }
  this->Width = w;
  this->Height = h;
  this->Current = 0;
  this->NumberOfBalls = n;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::GetState(sdftrace::particles::State& state)
{
  if (!this->Framebuffers[this->Current] || !this->Initialize())
  {
    return this->Fail("No particle state on the GPU");
  }
  auto* win = static_cast<vtkOpenGLRenderWindow*>(this->RenderWindow);
  // Kept between calls, as the caller's state may be: fresh pages cost a page fault each
  // (a third of a second for 1M balls on a virtual machine), the copies do not.
  const size_t texels = static_cast<size_t>(this->Width) * static_cast<size_t>(this->Height);
  std::vector<float>& buffer = this->ReadBuffer;
  buffer.resize(texels * 4);
  if (state.GetNumberOfBalls() != this->NumberOfBalls ||
    state.VelocitySpare.size() != state.PositionRadius.size())
  {
    state.Resize(this->NumberOfBalls);
  }
  std::vector<float>* out[2] = { &state.PositionRadius, &state.VelocitySpare };
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushFramebufferBindings();
  this->Framebuffers[this->Current]->Bind(vtkOpenGLFramebufferObject::GetReadMode());
  for (int i = 0; i < 2; ++i)
  {
    this->Framebuffers[this->Current]->ActivateReadBuffer(static_cast<unsigned int>(i));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, this->Width, this->Height, GL_RGBA, GL_FLOAT, buffer.data());
    for (vtkIdType b = 0; b < this->NumberOfBalls; ++b)
    {
      const size_t t = static_cast<size_t>(this->Texels[static_cast<size_t>(b)]);
      std::copy_n(buffer.begin() + 4 * t, 4, out[i]->begin() + 4 * b);
    }
  }
  ostate->PopFramebufferBindings();
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
  {
    return this->Fail("Reading the particle textures back failed (OpenGL error ", err, ")");
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::BuildProgram(vtkSDFNode* sdf, int subSteps)
{
  auto* win = static_cast<vtkOpenGLRenderWindow*>(this->RenderWindow);
  // The shader is rebuilt only when the source changes: the tree's structure, or a value
  // that does not depend on time (written as a literal), that is, an edit. The values
  // that change with time go up as sdfP every step.
  vtkSDFSceneShader* scene = this->SceneShader;
  if (!scene->Update(sdf))
  {
    return this->Fail(scene->GetLastError());
  }
  if (this->Quad && this->FreeQuad && scene->GetSourceVersion() == this->BuiltSourceVersion &&
    subSteps == this->BuiltSubSteps)
  {
    return true;
  }
  GLint maxUniforms = 0;
  glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &maxUniforms);
  if (maxUniforms > 0 && scene->GetNumberOfUniformValues() > maxUniforms - 64)
  {
    return this->Fail("The SDF has ", scene->GetNumberOfUniformValues(),
      " parameter values; the fragment shader holds at most ", maxUniforms - 64);
  }
  this->ReleasePrograms();
  std::unique_ptr<vtkOpenGLQuadHelper>* quads[2] = { &this->FreeQuad, &this->Quad };
  for (int pass = 0; pass < 2; ++pass)
  {
    std::string fs = sdfParticlePassFS;
    // The free pass's sub-step count is a constant: its loop unrolls into straight code,
    // which llvmpipe runs about twice as fast as a loop of one iteration.
    vtkShaderProgram::Substitute(fs, "//SDF::PassMode::Dec",
      pass == 0 ? "#define SDF_PARTICLE_FREE_PASS\n#define SDF_PARTICLE_SUBSTEPS " +
          std::to_string(subSteps)
                : std::string());
    vtkShaderProgram::Substitute(fs, "//SDF::Scene::Dec", scene->GetSource());
    vtkShaderProgram::Substitute(fs, "//SDF::ParticleStep::Dec", sdfParticleStep);
    quads[pass]->reset(new vtkOpenGLQuadHelper(win, nullptr, fs.c_str(), ""));
    if (!(*quads[pass])->Program || !(*quads[pass])->Program->GetCompiled())
    {
      this->ReleasePrograms();
      return this->Fail("The particle shader did not compile or link");
    }
  }
  this->BuiltSourceVersion = scene->GetSourceVersion();
  this->BuiltSubSteps = subSteps;
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUSimulator::ReleasePrograms()
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(this->RenderWindow);
  for (auto* quad : { &this->FreeQuad, &this->Quad })
  {
    if (*quad && win && this->ContextOK)
    {
      (*quad)->ReleaseGraphicsResources(win);
    }
    quad->reset();
  }
  this->BuiltSourceVersion = 0;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUSimulator::Step(vtkSDFNode* sdf, const sdftrace::particles::Settings& s)
{
  if (!sdf)
  {
    return this->Fail("Step needs an SDF");
  }
  if (!this->Framebuffers[this->Current] || !this->Initialize())
  {
    return this->Fail("No particle state on the GPU: SetState first");
  }
  const double lipschitz = sdf->GetLipschitz();
  if (!(lipschitz > 0.0) || !std::isfinite(lipschitz))
  {
    return this->Fail("Invalid Lipschitz constant ", lipschitz);
  }
  auto* win = static_cast<vtkOpenGLRenderWindow*>(this->RenderWindow);
  if (!this->BuildProgram(sdf, s.SubSteps))
  {
    return false;
  }
  vtkOpenGLState* ostate = win->GetState();

  // Leave the caller's state as it was: this may run in the middle of a render.
  vtkOpenGLState::ScopedglViewport savedViewport(ostate);
  vtkOpenGLState::ScopedglColorMask savedColorMask(ostate);
  vtkOpenGLState::ScopedglDepthMask savedDepthMask(ostate);
  vtkOpenGLState::ScopedglDepthFunc savedDepthFunc(ostate);
  vtkOpenGLState::ScopedglEnableDisable savedDepth(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedBlend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable savedScissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable savedCull(ostate, GL_CULL_FACE);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDisable(GL_CULL_FACE);
  ostate->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ostate->vtkglEnable(GL_DEPTH_TEST);

  const int src = this->Current;
  int dst = 1 - src;
  ostate->PushFramebufferBindings();
  this->Framebuffers[dst]->Bind();
  this->Framebuffers[dst]->ActivateDrawBuffers(2);
  ostate->vtkglViewport(0, 0, this->Width, this->Height);

  this->Textures[src][0]->Activate();
  this->Textures[src][1]->Activate();
  bool texturesOK = true;
  for (auto* quad : { this->FreeQuad.get(), this->Quad.get() })
  {
    vtkShaderProgram* program = quad->Program;
    win->GetShaderCache()->ReadyShaderProgram(program);
    program->SetUniformi("sdfParticlePositionRadius", this->Textures[src][0]->GetTextureUnit());
    program->SetUniformi("sdfParticleVelocity", this->Textures[src][1]->GetTextureUnit());
    program->SetUniform3f("sdfParticleGravity", s.Gravity);
    program->SetUniformf("sdfParticleTimeStep", s.SubStepLength);
    program->SetUniformf("sdfParticleRestitution", s.Restitution);
    program->SetUniformf("sdfParticleFriction", s.Friction);
    program->SetUniformf("sdfParticleDamping", s.Damping);
    program->SetUniformf("sdfParticleInvLipschitz", static_cast<float>(1.0 / lipschitz));
    program->SetUniformi("sdfParticlePushOutIterations", s.PushOutIterations);
    program->SetUniformi("sdfParticleSubSteps", s.SubSteps);
    program->SetUniformi("sdfParticleSDFChanged", s.SDFChanged ? 1 : 0);
    // The scene's parameters (sdfP) and grid textures, uploaded on the first program.
    texturesOK = this->SceneShader->Bind(win, program) && texturesOK;
  }
  if (texturesOK)
  {
    // Free pass: every texel, writing its depth (0 done, 1 not).
    ostate->vtkglDepthFunc(GL_ALWAYS);
    ostate->vtkglDepthMask(GL_TRUE);
    win->GetShaderCache()->ReadyShaderProgram(this->FreeQuad->Program);
    this->FreeQuad->Render();
    // Full step where the free pass left depth 1: the quad lies at depth 0.5.
    ostate->vtkglDepthFunc(GL_LESS);
    ostate->vtkglDepthMask(GL_FALSE);
    win->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
    this->Quad->Render();
  }
  this->SceneShader->Deactivate();
  this->Textures[src][0]->Deactivate();
  this->Textures[src][1]->Deactivate();
  std::string error = texturesOK ? std::string() : this->SceneShader->GetLastError();
  bool ok = texturesOK;
  if (ok && s.BallCollisions && this->NumberOfBalls > 1 && this->LargestRadius > 0.0f)
  {
    // Ball-ball collisions: from the set the step wrote, ending in the set they wrote last.
    const vtkSDFParticleGPUCollisions::Sets sets = {
      { { this->Textures[0][0], this->Textures[0][1] },
        { this->Textures[1][0], this->Textures[1][1] } },
      { this->Framebuffers[0], this->Framebuffers[1] }, this->Width, this->Height
    };
    const vtkSDFParticleGPUCollisions::Parameters p = { 1.0f / (2.0f * this->LargestRadius),
      s.BallRestitution, s.BallCollisionIterations, static_cast<float>(1.0 / lipschitz),
      s.PushOutIterations, this->SceneShader };
    ok = this->Collisions->Run(win, sets, dst, p, error);
  }
  ostate->PopFramebufferBindings();
  if (!ok)
  {
    return this->Fail(error);
  }
  this->Current = dst;
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUSimulator::ReleaseGraphicsResources()
{
  auto* win = vtkOpenGLRenderWindow::SafeDownCast(this->RenderWindow);
  const bool live = win && this->ContextOK;
  if (live)
  {
    win->MakeCurrent();
  }
  this->ReleasePrograms();
  this->Collisions->ReleaseGraphicsResources(live ? win : nullptr);
  for (auto& fbo : this->Framebuffers)
  {
    if (fbo)
    {
      if (live)
      {
        fbo->ReleaseGraphicsResources(win);
      }
      fbo->Delete();
      fbo = nullptr;
    }
  }
  for (auto& set : this->Textures)
  {
    for (auto& t : set)
    {
      if (t)
      {
        if (live)
        {
          t->ReleaseGraphicsResources(win);
        }
        t->Delete();
        t = nullptr;
      }
    }
  }
  this->SceneShader->ReleaseGraphicsResources(win);
  this->NumberOfBalls = 0;
  this->Texels.clear();
  this->ReadBuffer = std::vector<float>();
  this->Width = this->Height = 0;
  this->Current = 0;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RenderWindow: " << this->RenderWindow << (this->OwnsWindow ? " (own)" : "")
     << "\n";
  os << indent << "MaximumTextureSize: " << this->MaximumTextureSize << "\n";
  os << indent << "ContextTextureSize: " << this->ContextTextureSize << "\n";
  os << indent << "Texture: " << this->Width << " x " << this->Height << "\n";
  os << indent << "Current: " << this->Current << "\n";
}
