#include "vtkSDFParticleGPUCollisions.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkSDFSceneShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include "sdfParticleCollide.h"
#include "sdfParticleCollideFS.h"
#include "sdfParticleStep.h"

#include <utility>

namespace
{
// Texel indices go through the pairs as floats: exact below 2^24.
const long long MaximumTexels = 1LL << 24;

// An RG32F texture of w x h texels and a framebuffer drawing into it; false with error.
bool MakeTarget(vtkOpenGLRenderWindow* win, unsigned int w, unsigned int h, vtkTextureObject*& t,
  vtkOpenGLFramebufferObject*& fbo, std::string& error)
{
  if (!t)
  {
    t = vtkTextureObject::New();
  }
  t->SetContext(win);
  t->SetInternalFormat(GL_RG32F);
  t->SetFormat(GL_RG);
  t->SetDataType(GL_FLOAT);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  if (!t->Create2D(w, h, 2, VTK_FLOAT, false))
  {
    error = "Could not create an RG32F texture for the ball collisions";
    return false;
  }
  if (!fbo)
  {
    fbo = vtkOpenGLFramebufferObject::New();
  }
  fbo->SetContext(win);
  fbo->Bind();
  fbo->AddColorAttachment(0, t);
  fbo->ActivateDrawBuffers(1);
  const char* desc = nullptr;
  if (!vtkOpenGLFramebufferObject::GetFrameBufferStatus(
        vtkOpenGLFramebufferObject::GetDrawMode(), desc))
  {
    error = std::string("The ball collisions' framebuffer is incomplete: ") + (desc ? desc : "?");
    return false;
  }
  return true;
}

int CeilLog2(long long n)
{
  int k = 0;
  while ((1LL << k) < n)
  {
    ++k;
  }
  return k;
}
}

//------------------------------------------------------------------------------
vtkSDFParticleGPUCollisions::vtkSDFParticleGPUCollisions() = default;

//------------------------------------------------------------------------------
vtkSDFParticleGPUCollisions::~vtkSDFParticleGPUCollisions()
{
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUCollisions::Prepare(
  vtkOpenGLRenderWindow* win, int w, int h, std::string& error)
{
  const long long texels = static_cast<long long>(w) * h;
  if (texels > MaximumTexels)
  {
    error = "Ball collisions on the GPU hold at most 2^24 texels; the balls take " +
      std::to_string(texels) + " (turn UseGPU off for the CPU reference)";
    return false;
  }
  const int log2n = CeilLog2(std::max(texels, 2LL));
  const int widthLog2 = (log2n + 1) / 2;
  const int height = 1 << (log2n - widthLog2);
  if (this->Cells[0] && this->CellCount == (1 << log2n) && this->CellsWidthLog2 == widthLog2 &&
    this->CountsWidth == w && this->CountsHeight == h)
  {
    return true;
  }
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  if ((1 << widthLog2) > maxSize)
  {
    error = "The cell list of " + std::to_string(texels) + " texels needs textures " +
      std::to_string(1 << widthLog2) + " wide; GL_MAX_TEXTURE_SIZE is " + std::to_string(maxSize);
    return false;
  }
  for (int i = 0; i < 2; ++i)
  {
    if (!MakeTarget(win, 1u << widthLog2, static_cast<unsigned int>(height), this->Cells[i],
          this->CellFramebuffers[i], error))
    {
      return false;
    }
  }
  if (!MakeTarget(win, static_cast<unsigned int>(w), static_cast<unsigned int>(h), this->Counts,
        this->CountsFramebuffer, error))
  {
    return false;
  }
  this->CountsWidth = w;
  this->CountsHeight = h;
  this->CellsWidthLog2 = widthLog2;
  this->CellsHeight = height;
  this->CellCount = 1 << log2n;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUCollisions::BuildPrograms(
  vtkOpenGLRenderWindow* win, vtkSDFSceneShader* scene, std::string& error)
{
  if (this->CollideQuad && scene->GetSourceVersion() == this->BuiltSourceVersion)
  {
    return true;
  }
  // The response pass holds the scene (its source changes with an edit); the others not.
  const char* defines[4] = { "#define SDF_PARTICLE_KEYS\n", "#define SDF_PARTICLE_SORT\n",
    "#define SDF_PARTICLE_COUNT\n", "#define SDF_PARTICLE_BALL_APPLY\n" };
  std::unique_ptr<vtkOpenGLQuadHelper>* quads[4] = { &this->KeysQuad, &this->SortQuad,
    &this->CountQuad, &this->CollideQuad };
  for (int pass = 0; pass < 4; ++pass)
  {
    if (*quads[pass] && pass < 3)
    {
      continue;
    }
    if (*quads[pass])
    {
      (*quads[pass])->ReleaseGraphicsResources(win);
    }
    std::string fs = sdfParticleCollideFS;
    vtkShaderProgram::Substitute(fs, "//SDF::CollidePass::Dec", defines[pass]);
    vtkShaderProgram::Substitute(fs, "//SDF::Scene::Dec", pass == 3 ? scene->GetSource() : "");
    vtkShaderProgram::Substitute(
      fs, "//SDF::ParticleStep::Dec", pass == 3 ? std::string(sdfParticleStep) : "");
    vtkShaderProgram::Substitute(fs, "//SDF::Collide::Dec", sdfParticleCollide);
    quads[pass]->reset(new vtkOpenGLQuadHelper(win, nullptr, fs.c_str(), ""));
    if (!(*quads[pass])->Program || !(*quads[pass])->Program->GetCompiled())
    {
      this->ReleaseGraphicsResources(win);
      error = "The ball collision shader did not compile or link";
      return false;
    }
  }
  this->BuiltSourceVersion = scene->GetSourceVersion();
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUCollisions::SortPairs(
  vtkOpenGLRenderWindow* win, const Sets& sets, int current, float invCell)
{
  vtkOpenGLState* ostate = win->GetState();
  ostate->vtkglViewport(0, 0, 1 << this->CellsWidthLog2, this->CellsHeight);
  // The pairs of every texel.
  this->CellFramebuffers[0]->Bind();
  this->CellFramebuffers[0]->ActivateDrawBuffers(1);
  vtkTextureObject* positions = sets.Textures[current][0];
  positions->Activate();
  vtkShaderProgram* keys = this->KeysQuad->Program;
  win->GetShaderCache()->ReadyShaderProgram(keys);
  keys->SetUniformi("sdfParticlePositionRadius", positions->GetTextureUnit());
  keys->SetUniformi("sdfParticleCellsWidthLog2", this->CellsWidthLog2);
  keys->SetUniformi("sdfParticleCellCount", this->CellCount);
  keys->SetUniformf("sdfParticleInvCell", invCell);
  this->KeysQuad->Render();
  positions->Deactivate();
  // The bitonic sort, ping-pong between the two cell textures.
  int src = 0;
  vtkShaderProgram* sort = this->SortQuad->Program;
  win->GetShaderCache()->ReadyShaderProgram(sort);
  sort->SetUniformi("sdfParticleCellsWidthLog2", this->CellsWidthLog2);
  sort->SetUniformi("sdfParticleCellCount", this->CellCount);
  for (int span = 2; span <= this->CellCount; span <<= 1)
  {
    for (int stride = span >> 1; stride > 0; stride >>= 1)
    {
      this->CellFramebuffers[1 - src]->Bind();
      this->CellFramebuffers[1 - src]->ActivateDrawBuffers(1);
      this->Cells[src]->Activate();
      sort->SetUniformi("sdfParticleCells", this->Cells[src]->GetTextureUnit());
      sort->SetUniformi("sdfParticleSortSpan", span);
      sort->SetUniformi("sdfParticleSortStride", stride);
      this->SortQuad->Render();
      this->Cells[src]->Deactivate();
      src = 1 - src;
    }
  }
  this->SortedSet = src;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUCollisions::RenderWalk(vtkOpenGLRenderWindow* win, vtkOpenGLQuadHelper* quad,
  vtkTextureObject* pr, vtkTextureObject* vs, vtkTextureObject* cells, const Parameters& p)
{
  vtkShaderProgram* program = quad->Program;
  win->GetShaderCache()->ReadyShaderProgram(program);
  program->SetUniformi("sdfParticlePositionRadius", pr->GetTextureUnit());
  program->SetUniformi("sdfParticleVelocity", vs->GetTextureUnit());
  program->SetUniformi("sdfParticleCells", cells->GetTextureUnit());
  if (quad == this->CollideQuad.get())
  {
    program->SetUniformi("sdfParticleCounts", this->Counts->GetTextureUnit());
  }
  program->SetUniformi("sdfParticleCellsWidthLog2", this->CellsWidthLog2);
  program->SetUniformi("sdfParticleCellCount", this->CellCount);
  program->SetUniformf("sdfParticleInvCell", p.InvCell);
  program->SetUniformf("sdfParticleBallRestitution", p.Restitution);
  program->SetUniformf("sdfParticleInvLipschitz", p.InvLipschitz);
  program->SetUniformi("sdfParticlePushOutIterations", p.PushOutIterations);
  quad->Render();
}

//------------------------------------------------------------------------------
bool vtkSDFParticleGPUCollisions::Run(vtkOpenGLRenderWindow* win, const Sets& sets, int& current,
  const Parameters& p, std::string& error)
{
  if (!this->Prepare(win, sets.Width, sets.Height, error) ||
    !this->BuildPrograms(win, p.Scene, error))
  {
    return false;
  }
  const float invCell = p.InvCell;
  vtkOpenGLState* ostate = win->GetState();
  ostate->vtkglDisable(GL_DEPTH_TEST);
  this->SortPairs(win, sets, current, invCell);

  ostate->vtkglViewport(0, 0, sets.Width, sets.Height);
  vtkTextureObject* cells = this->Cells[this->SortedSet];
  cells->Activate();
  // The scene's parameters and grid textures, for the push-out in the response pass.
  win->GetShaderCache()->ReadyShaderProgram(this->CollideQuad->Program);
  if (!p.Scene->Bind(win, this->CollideQuad->Program))
  {
    cells->Deactivate();
    error = p.Scene->GetLastError();
    return false;
  }
  for (int it = 0; it < p.Iterations; ++it)
  {
    // The contact counts, then the responses, both from set current.
    vtkTextureObject* pr = sets.Textures[current][0];
    vtkTextureObject* vs = sets.Textures[current][1];
    pr->Activate();
    vs->Activate();
    this->CountsFramebuffer->Bind();
    this->CountsFramebuffer->ActivateDrawBuffers(1);
    this->RenderWalk(win, this->CountQuad.get(), pr, vs, cells, p);
    const int dst = 1 - current;
    sets.Framebuffers[dst]->Bind();
    sets.Framebuffers[dst]->ActivateDrawBuffers(2);
    this->Counts->Activate();
    this->RenderWalk(win, this->CollideQuad.get(), pr, vs, cells, p);
    this->Counts->Deactivate();
    pr->Deactivate();
    vs->Deactivate();
    current = dst;
  }
  p.Scene->Deactivate();
  cells->Deactivate();
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR)
  {
    error = "The ball collision passes failed (OpenGL error " + std::to_string(err) + ")";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleGPUCollisions::ReleaseGraphicsResources(vtkOpenGLRenderWindow* win)
{
  for (auto* quad : { &this->KeysQuad, &this->SortQuad, &this->CountQuad, &this->CollideQuad })
  {
    if (*quad && win)
    {
      (*quad)->ReleaseGraphicsResources(win);
    }
    quad->reset();
  }
  for (vtkOpenGLFramebufferObject** fbo :
    { &this->CellFramebuffers[0], &this->CellFramebuffers[1], &this->CountsFramebuffer })
  {
    if (*fbo && win)
    {
      (*fbo)->ReleaseGraphicsResources(win);
    }
    if (*fbo)
    {
      (*fbo)->Delete();
      *fbo = nullptr;
    }
  }
  for (vtkTextureObject** t : { &this->Cells[0], &this->Cells[1], &this->Counts })
  {
    if (*t && win)
    {
      (*t)->ReleaseGraphicsResources(win);
    }
    if (*t)
    {
      (*t)->Delete();
      *t = nullptr;
    }
  }
  this->CellCount = 0;
  this->BuiltSourceVersion = 0;
  this->CountsWidth = this->CountsHeight = 0;
}
