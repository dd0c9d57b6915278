/**
 * @class   vtkSDFParticleGPUCollisions
 * @brief   The ball-ball collisions of the GPU path: a cell list sorted on the GPU and
 *          Jacobi passes of the shared pair response, fragment passes over the particle
 *          textures.
 *
 * Private to SDFTrace::Particles (vtkSDFParticleGPUSimulator, after the SDF step when
 * Settings::BallCollisions is on). Shaders/particles/sdfParticleCollideFS.glsl: one pass
 * writes the (cell key, texel) pair of every texel into an RG32F texture of a power-of-two
 * number of texels, a bitonic sort orders them (log2(n) (log2(n) + 1) / 2 passes, ping-pong
 * between two such textures), then each Jacobi pass counts the contacts of every ball
 * into an RG32F texture and computes the responses, both reading the particle set the
 * last one wrote, and writes the other; the response pass holds the scene's GLSL (as the
 * step's pass, from the simulator's vtkSDFSceneShader) to push a moved ball out of the SDF. The
 * cells, the order of the pairs and the response are those of the CPU reference,
 * vtkSDFParticleCollisions; the sums run over a cell's balls in texel order instead of ball order,
 * so the two agree to rounding.
 *
 * The caller's context is current, its framebuffer bindings pushed; the passes change the
 * viewport and the depth test, which the caller restores.
 */
#ifndef vtkSDFParticleGPUCollisions_h
#define vtkSDFParticleGPUCollisions_h

#include <memory> // std::unique_ptr
#include <string> // std::string

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkSDFSceneShader;
class vtkTextureObject;

class vtkSDFParticleGPUCollisions
{
public:
  vtkSDFParticleGPUCollisions();
  ~vtkSDFParticleGPUCollisions();

  /** The particle sets of the simulator: textures (centre, velocity) and framebuffers. */
  struct Sets
  {
    vtkTextureObject* Textures[2][2];
    vtkOpenGLFramebufferObject* Framebuffers[2];
    int Width, Height;
  };

  /** The settings of one run. */
  struct Parameters
  {
    float InvCell;      // 1 / the cell side (the largest diameter)
    float Restitution;  // of the balls
    int Iterations;     // Jacobi passes
    float InvLipschitz; // of the scene, for the push-out
    int PushOutIterations;
    vtkSDFSceneShader* Scene; // Update()d for this step
  };

  /**
   * Resolves the contacts of the balls in set `current` (which becomes the set holding
   * the result). False with error.
   */
  bool Run(vtkOpenGLRenderWindow* win, const Sets& sets, int& current, const Parameters& p,
    std::string& error);

  /** Frees the textures, framebuffers and programs. */
  void ReleaseGraphicsResources(vtkOpenGLRenderWindow* win);

private:
  bool Prepare(vtkOpenGLRenderWindow* win, int w, int h, std::string& error);
  bool BuildPrograms(vtkOpenGLRenderWindow* win, vtkSDFSceneShader* scene, std::string& error);
  void SortPairs(vtkOpenGLRenderWindow* win, const Sets& sets, int current, float invCell);
  // Draws one of the two passes that walk the cells (counts or responses).
  void RenderWalk(vtkOpenGLRenderWindow* win, vtkOpenGLQuadHelper* quad, vtkTextureObject* pr,
    vtkTextureObject* vs, vtkTextureObject* cells, const Parameters& p);

  vtkTextureObject* Cells[2] = { nullptr, nullptr };
  vtkOpenGLFramebufferObject* CellFramebuffers[2] = { nullptr, nullptr };
  int CellsWidthLog2 = 0, CellsHeight = 0, CellCount = 0;
  int SortedSet = 0;                  // the cell texture holding the sorted pairs
  vtkTextureObject* Counts = nullptr; // RG32F, per texel: the ball's approaching pairs
  vtkOpenGLFramebufferObject* CountsFramebuffer = nullptr;
  int CountsWidth = 0, CountsHeight = 0;
  std::unique_ptr<vtkOpenGLQuadHelper> KeysQuad, SortQuad, CountQuad, CollideQuad;
  unsigned long BuiltSourceVersion = 0; // of the scene in CollideQuad

  vtkSDFParticleGPUCollisions(const vtkSDFParticleGPUCollisions&) = delete;
  void operator=(const vtkSDFParticleGPUCollisions&) = delete;
};

#endif
