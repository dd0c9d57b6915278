/**
 * @class   vtkSDFSceneImporter
 * @brief   Imports an SDFTrace scene file into a render window, the way vtkImporter
 *          subclasses import 3DS or glTF files.
 *
 * Input: a scene file (SetFileName()), scene text (SetInputString()), or a vtkSDFScene
 * read or built in code (SetScene()); the format is docs/scene-format.md. Output, on the first
 * renderer of the render window (created if none is set, as vtkImporter does): the sphere-traced
 * SDF actor (a vtkActor with a vtkSDFMapper holding the tree, its colouring, step cap, bounds, soft
 * shadows and ambient occlusion, and the "material" as its vtkProperty), an actor per polydata
 * prop, the scene's vtkLight objects (and a vtkLightKit), its vtkCamera (or a camera reset to the
 * scene's bounds), the background, the window size, and VTK's shadow-map passes when the scene asks
 * for them.
 *
 * Each world section is read through a field table (vtkSDFSceneSections.h): every key is
 * checked against its kind and range before anything is added. Errors name the JSON
 * pointer of the fault (`/camera/viewAngle: must be an angle in (0, 180) degrees, got
 * 200`), prefixed by the file name for files; they go to vtkErrorMacro and GetLastError(),
 * and a failed Read() adds nothing to the renderer. ReadScene() does the reading and
 * checking alone, without a render window.
 *
 * The objects created are tagged for vtkSDFSceneExporter: each prop actor carries its
 * "props" item as JSON under DESCRIPTION() in its property keys, the camera its "camera"
 * section in its information, and the light kit's lights LIGHT_KIT().
 * UpdateTimeStep(t) sets the time of the trees it imported (no re-import).
 *
 * Example: Tools/sdftraceRenderCommand.cxx, Examples/Cxx/DefaultScene.cxx
 */
#ifndef vtkSDFSceneImporter_h
#define vtkSDFSceneImporter_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkImporter.h"

#include <memory> // std::unique_ptr
#include <string> // std::string

class vtkActor;
class vtkAlgorithm;
class vtkInformationIntegerKey;
class vtkInformationStringKey;
class vtkSDFMapper;
class vtkSDFScene;

class SDFTRACERENDERING_EXPORT vtkSDFSceneImporter : public vtkImporter
{
public:
  static vtkSDFSceneImporter* New();
  vtkTypeMacro(vtkSDFSceneImporter, vtkImporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The scene file to import. Setting it drops the current Scene and clears
   * InputString; the next ReadScene() (or Read()) reads the file into a new one.
   */
  void SetFileName(const char* name);
  const char* GetFileName() { return this->FileName.c_str(); }
  ///@}

  ///@{
  /**
   * Scene JSON text to import in place of a file, read by the next ReadScene(). Setting
   * it drops the current Scene and clears FileName.
   */
  void SetInputString(const char* json);
  const char* GetInputString() { return this->InputString.c_str(); }
  ///@}

  ///@{
  /**
   * The scene to import, as it is (its time, its trees); setting it clears FileName and
   * InputString.
   */
  void SetScene(vtkSDFScene* scene);
  vtkGetObjectMacro(Scene, vtkSDFScene);
  ///@}

  /**
   * Reads the scene (InputString or the file, when no Scene is set) and checks every
   * section, creating the objects Read() will add (GetSDFActor(), the prop actors, the
   * camera and lights) without touching a render window. False on the first fault, with
   * GetLastError(). Read() calls it first.
   */
  bool ReadScene();

  /**
   * Reads the file props' meshes and updates every prop's source, giving each prop actor
   * its mapper; after ReadScene(). False on a missing file or an unknown mesh format,
   * with GetLastError(). Read() calls it after ReadScene().
   */
  bool LoadPropFiles();

  /** The last error (empty after a success), valid UTF-8. */
  const char* GetLastError();

  ///@{
  /** The SDF actor and its mapper, after ReadScene() or Read(). */
  vtkGetObjectMacro(SDFActor, vtkActor);
  vtkGetObjectMacro(SDFMapper, vtkSDFMapper);
  ///@}

  ///@{
  /**
   * The prop actors, in the scene's order, and the source of each (a vtkPlaneSource,
   * vtkSphereSource, vtkCubeSource, vtkTransformPolyDataFilter of a vtkCylinderSource, or
   * the file's reader), after ReadScene() or Read().
   */
  int GetNumberOfPropActors();
  vtkActor* GetPropActor(int i);
  vtkAlgorithm* GetPropSource(int i);
  ///@}

  /** Whether the scene's camera gives its parallelScale (else VTK's default applies). */
  vtkGetMacro(CameraParallelScaleGiven, bool);

  ///@{
  /** Edge of the shadow maps, in texels, when the scene asks for them (default 1024). */
  vtkSetClampMacro(ShadowMapResolution, int, 16, 16384);
  vtkGetMacro(ShadowMapResolution, int);
  ///@}

  /**
   * Renders ren through VTK's shadow-map passes (vtkShadowMapBakerPass, then
   * vtkShadowMapPass, inside a vtkCameraPass), so every light that is not a headlight
   * casts the shadows of SDF actors and meshes on both. Read() calls it when the scene
   * asks for shadow maps; any renderer may use it the same way.
   */
  static void UseShadowMaps(vtkRenderer* ren, int resolution = 1024);
  /** Whether ren renders through the passes UseShadowMaps() sets. */
  static bool UsesShadowMaps(vtkRenderer* ren);

  /**
   * Composes translucent actors by dual depth peeling (SetUseDepthPeeling(1), up to 8
   * peels, no occlusion cut-off) and turns the render window's multisampling off, which
   * VTK 9.2's peeling needs. Read() calls it when the SDF actor or a prop has an opacity
   * below 1.
   */
  static void UseDepthPeeling(vtkRenderer* ren);

  ///@{
  /**
   * The scene's time: UpdateTimeStep(t) sets it on the imported trees and the SDF
   * mapper. A scene whose trees have time expressions has one animation, "time"; its
   * expressions take any t, so there is no time range to report.
   */
  void UpdateTimeStep(double timeValue) override;
  vtkIdType GetNumberOfAnimations() override;
  std::string GetAnimationName(vtkIdType animationIndex) override;
  bool IsAnimationEnabled(vtkIdType animationIndex) override;
  ///@}

  /** A line per imported object: the SDF, props, lights. */
  std::string GetOutputsDescription() override;

  /** The JSON an imported object was read from (prop actors' keys, the camera's info). */
  static vtkInformationStringKey* DESCRIPTION();
  /** Marks the lights of the scene's light kit ("render": {"lightKit": true}). */
  static vtkInformationIntegerKey* LIGHT_KIT();

protected:
  vtkSDFSceneImporter();
  ~vtkSDFSceneImporter() override;

  int ImportBegin() override;
  void ImportActors(vtkRenderer* ren) override;
  void ImportCameras(vtkRenderer* ren) override;
  void ImportLights(vtkRenderer* ren) override;
  void ImportProperties(vtkRenderer* ren) override;
  void ImportEnd() override;

  bool Fail(const std::string& message);
  bool ReadSections();
  bool ReadLights(const std::string& text);
  bool ReadProps(const std::string& text);
  bool HasTranslucentActor();

  std::string FileName;
  std::string InputString;
  vtkSDFScene* Scene = nullptr;
  vtkActor* SDFActor = nullptr;
  vtkSDFMapper* SDFMapper = nullptr;
  bool CameraParallelScaleGiven = false;
  int ShadowMapResolution = 1024;

private:
  vtkSDFSceneImporter(const vtkSDFSceneImporter&) = delete;
  void operator=(const vtkSDFSceneImporter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
