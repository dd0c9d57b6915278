/**
 * @class   vtkSDFSceneTextures
 * @brief   The 3D textures a traced scene samples (vtkSDFGrid nodes): uploaded when their
 *          image changes, bound for each draw.
 *
 * Input: the vtkSDFGLSLWriter that emitted the scene (its GetTexture(i) images, one float
 * per point) and the shader program. Output: one GL_R32F 3D texture per image, filtered
 * trilinearly by the hardware, bound to the sampler the writer names
 * (vtkSDFGLSLWriter::GetTextureName). Used by vtkSDFMapper; tests in
 * Testing/Rendering/TestSDFMapperColoring.cxx and Testing/Filters (grids from OpenVDB).
 */
#ifndef vtkSDFSceneTextures_h
#define vtkSDFSceneTextures_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkObject.h"

#include <vector> // std::vector

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkSDFGLSLWriter;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

class SDFTRACERENDERING_EXPORT vtkSDFSceneTextures : public vtkObject
{
public:
  static vtkSDFSceneTextures* New();
  vtkTypeMacro(vtkSDFSceneTextures, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Uploads the writer's images that are new or modified, activates every texture and
   * sets the program's samplers to their units. An image that is not one float per point,
   * or that the context refuses, is an error (vtkErrorMacro) and left unbound.
   */
  void Bind(vtkSDFGLSLWriter* writer, vtkOpenGLRenderWindow* win, vtkShaderProgram* program);

  /** Frees the texture units Bind() took (after the draw). */
  void Deactivate();

  void ReleaseGraphicsResources(vtkWindow* win);

protected:
  vtkSDFSceneTextures() = default;
  ~vtkSDFSceneTextures() override;

  struct SceneTexture
  {
    vtkTextureObject* Texture = nullptr;
    vtkImageData* Image = nullptr; // compared only, never dereferenced
    vtkMTimeType Uploaded = 0;
  };
  std::vector<SceneTexture> Textures;

private:
  vtkSDFSceneTextures(const vtkSDFSceneTextures&) = delete;
  void operator=(const vtkSDFSceneTextures&) = delete;
};

#endif
