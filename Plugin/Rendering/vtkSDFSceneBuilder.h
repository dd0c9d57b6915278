/**
 * @class   vtkSDFSceneBuilder
 * @brief   Puts a vtkSDFScene into a vtkRenderer: the sphere-traced SDF actor, the
 *          polydata props, the lights and the camera.
 *
 * Input: a vtkSDFScene (e.g. from vtkSDFScene::ReadFromFile or
 * vtkSDFDefaultScene::CreateScene()). Output: actors and lights added to the renderer
 * given to Build(); the SDF actor and its vtkSDFMapper are kept for later changes
 * (time, colouring). Props that fail to load (missing file) make Build() fail with an
 * error naming the file.
 * Example: Tools/sdftrace.cxx
 */
#ifndef vtkSDFSceneBuilder_h
#define vtkSDFSceneBuilder_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkObject.h"

class vtkActor;
class vtkRenderer;
class vtkSDFMapper;
class vtkSDFScene;

class SDFTRACERENDERING_EXPORT vtkSDFSceneBuilder : public vtkObject
{
public:
  static vtkSDFSceneBuilder* New();
  vtkTypeMacro(vtkSDFSceneBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The scene to build. */
  virtual void SetScene(vtkSDFScene* scene);
  vtkGetObjectMacro(Scene, vtkSDFScene);
  ///@}

  /**
   * Adds the scene's actors and lights to ren and sets its camera and background.
   * Returns false (with an error) on a scene without SDF or a prop that cannot be read.
   */
  bool Build(vtkRenderer* ren);

  /**
   * Renders ren through VTK's shadow-map passes (vtkShadowMapBakerPass, then
   * vtkShadowMapPass, inside a vtkCameraPass), so every light that is not a headlight
   * casts the shadows of SDF actors and meshes on both. Build() calls it when the scene
   * asks for shadow maps; any renderer may use it the same way.
   */
  static void UseShadowMaps(vtkRenderer* ren, int resolution = 1024);

  /** Sets the time of the SDF mapper (time-dependent parameters). */
  void SetTime(double t);

  vtkGetObjectMacro(SDFActor, vtkActor);
  vtkGetObjectMacro(SDFMapper, vtkSDFMapper);

protected:
  vtkSDFSceneBuilder();
  ~vtkSDFSceneBuilder() override;

  bool AddProps(vtkRenderer* ren);
  void AddLights(vtkRenderer* ren);
  void SetCamera(vtkRenderer* ren);

  vtkSDFScene* Scene = nullptr;
  vtkActor* SDFActor = nullptr;
  vtkSDFMapper* SDFMapper = nullptr;

private:
  vtkSDFSceneBuilder(const vtkSDFSceneBuilder&) = delete;
  void operator=(const vtkSDFSceneBuilder&) = delete;
};

#endif
