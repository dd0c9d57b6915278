/**
 * @class   vtkSDFParticleGPUSimulator
 * @brief   GPU ball simulation: two sets of two RGBA32F textures, one ball
 *          per texel, advanced by a full-screen fragment pass that reads one set and
 *          writes the other through a framebuffer object (ping-pong).
 *
 * Private to SDFTrace::Particles (vtkSDFParticleFilter with UseGPU on). Set 0/1 each hold
 * (centre, radius) and (velocity, spare) textures and one vtkOpenGLFramebufferObject with
 * both as colour attachments. The pass (Shaders/particles/sdfParticlePassFS.glsl) holds the
 * scene's GLSL and the shared step (sdfParticleStep.glsl). The scene's side is
 * vtkSDFSceneShader (SDFTrace::Rendering), as for vtkSDFMapper: the shader is rebuilt only
 * when its source changes (with constants inlined: the tree's structure or an edit),
 * parameter values go up as the uniform array sdfP each step, and grid nodes' images
 * become 3D R32F textures, uploaded when they change.
 *
 * The render window is the caller's (SetRenderWindow) or one it makes itself through
 * VTK's factory, offscreen. Every call saves and restores the framebuffer bindings,
 * viewport and the switches it touches, so it may run inside another render.
 *
 * Input: SetState() uploads balls, in Morton order of their centres over 4 x 4 texel blocks
 * (neighbours share SIMD lanes on a CPU rasterizer); Step() runs two passes: the free one
 * over every ball (one SDF evaluation), then the full step where the depth buffer says
 * it did not finish, then, with Settings::BallCollisions, the passes of
 * vtkSDFParticleGPUCollisions; GetState() reads both colour attachments of the current set back
 * with glReadPixels, in the balls' order.
 */
#ifndef vtkSDFParticleGPUSimulator_h
#define vtkSDFParticleGPUSimulator_h

#include "vtkSDFParticleSimulator.h"

#include <memory> // std::unique_ptr
#include <string> // std::string
#include <vector> // std::vector

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkRenderWindow;
class vtkSDFParticleGPUCollisions;
class vtkSDFSceneShader;
class vtkTextureObject;

class vtkSDFParticleGPUSimulator : public vtkSDFParticleSimulator
{
public:
  static vtkSDFParticleGPUSimulator* New();
  vtkTypeMacro(vtkSDFParticleGPUSimulator, vtkSDFParticleSimulator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The window whose context holds the textures; null: one is made on first use. */
  void SetRenderWindow(vtkRenderWindow* win);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /**
   * Largest texture side used (0: the context's GL_MAX_TEXTURE_SIZE). At most
   * side * side balls fit; a smaller value tests the limit.
   */
  vtkSetMacro(MaximumTextureSize, int);
  vtkGetMacro(MaximumTextureSize, int);
  ///@}

  /**
   * Makes the context current and checks it (OpenGL 3.2, float colour attachments).
   * False, with an error, when no usable context can be had.
   */
  bool Initialize();

  /** Texture side in effect (after Initialize()). */
  int GetEffectiveTextureSize();

  /**
   * Texture size for n balls in width, height; false with msg when n does not fit the
   * texture limit.
   */
  bool ComputeTextureSize(vtkIdType n, int& width, int& height, std::string& msg);

  bool SetState(const sdftrace::particles::State& state) override;
  bool GetState(sdftrace::particles::State& state) override;
  bool Step(vtkSDFNode* sdf, const sdftrace::particles::Settings& settings) override;

  /** Frees the textures, framebuffers and shader (the window stays). */
  void ReleaseGraphicsResources();

protected:
  vtkSDFParticleGPUSimulator();
  ~vtkSDFParticleGPUSimulator() override;

  bool BuildProgram(vtkSDFNode* sdf, int subSteps);
  void ReleasePrograms();

  vtkRenderWindow* RenderWindow = nullptr;
  bool OwnsWindow = false;
  bool ContextChecked = false, ContextOK = false; // the context's features, once
  int MaximumTextureSize = 0;
  int ContextTextureSize = 0;
  int Width = 0, Height = 0; // of the state textures
  int Current = 0;           // the set holding the latest state
  vtkTextureObject* Textures[2][2] = { { nullptr, nullptr }, { nullptr, nullptr } };
  vtkOpenGLFramebufferObject* Framebuffers[2] = { nullptr, nullptr };
  std::unique_ptr<vtkOpenGLQuadHelper> FreeQuad; // the free pass (depth: done or not)
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;     // the full step where the free pass was not
  std::vector<vtkIdType> Texels;                 // the texel (y * Width + x) of each ball
  std::vector<float> ReadBuffer;                 // GetState's copy of one texture
  // The scene's GLSL, parameters and grid textures; the passes are built from its source
  // version BuiltSourceVersion.
  vtkSDFSceneShader* SceneShader = nullptr;
  unsigned long BuiltSourceVersion = 0;
  int BuiltSubSteps = 0;
  // The ball-ball collisions (Settings::BallCollisions), with cells of the largest diameter.
  std::unique_ptr<vtkSDFParticleGPUCollisions> Collisions;
  float LargestRadius = 0.0f;

private:
  vtkSDFParticleGPUSimulator(const vtkSDFParticleGPUSimulator&) = delete;
  void operator=(const vtkSDFParticleGPUSimulator&) = delete;
};

#endif
