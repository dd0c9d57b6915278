/**
 * @class   vtkSDFScene
 * @brief   A whole SDF scene: the node tree, the time, and plain descriptions of the
 *          camera, lights, material, colouring, render settings and polydata props.
 *
 * Input: a scene JSON file or string (docs/scene-format.md), read with ReadFromFile() or
 * ReadFromString(); or a tree set with SetSDF() and settings set one by one.
 * Output: the SDF (GetSDF()), and plain data that the rendering module applies to a
 * renderer (Core does not depend on rendering). WriteToString() and WriteToFile() give
 * the JSON back; files are written to a temporary file and renamed, so a failed write
 * never leaves a half-written scene.
 *
 * Errors name the JSON pointer of the fault (`/sdf/children/1/radius: must be a positive
 * number, got -1`); they go to vtkErrorMacro and to GetLastError(). A failed read leaves
 * the scene as it was.
 *
 * Light types use the values of VTK_LIGHT_TYPE_* (vtkLight.h), so a renderer can pass
 * GetLightType(i) to vtkLight::SetLightType() as it is.
 *
 * Example: Examples/scenes/default.json (vtkSDFDefaultScene)
 */
#ifndef vtkSDFScene_h
#define vtkSDFScene_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"

#include <memory> // std::unique_ptr
#include <string> // std::string

class vtkSDFNode;

class SDFTRACECORE_EXPORT vtkSDFScene : public vtkObject
{
public:
  static vtkSDFScene* New();
  vtkTypeMacro(vtkSDFScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Light types; the values are vtkLight's. */
  enum LightTypes
  {
    HEADLIGHT = 1,
    CAMERA_LIGHT = 2,
    SCENE_LIGHT = 3
  };

  /** How the SDF actor is coloured. */
  enum ColoringModes
  {
    SOLID_COLORING = 0,   // the material colour
    NODE_COLORING = 1,    // per-node colours (vtkSDFNode::SetColor)
    STEP_COLORING = 2,    // number of tracing steps, mapped through ScalarRange
    DISTANCE_COLORING = 3 // distance to ColorSDF at the hit, mapped through ScalarRange
  };

  /** Polydata prop types. */
  enum PropTypes
  {
    PLANE_PROP = 0,
    SPHERE_PROP = 1,
    CUBE_PROP = 2,
    CYLINDER_PROP = 3,
    FILE_PROP = 4
  };

  ///@{
  /**
   * Reads a scene; false on failure (see GetLastError()), the scene unchanged.
   * ReadFromFile() also sets BaseDirectory to the file's directory.
   */
  bool ReadFromString(const std::string& json);
  bool ReadFromFile(const char* path);
  ///@}

  ///@{
  /** Writes the scene as JSON; WriteToFile() replaces the file atomically. */
  std::string WriteToString();
  bool WriteToFile(const char* path);
  ///@}

  /** The last read or write error (empty after a success). */
  const char* GetLastError();

  /** Makes this scene a copy of `other`, sharing its node trees. */
  void ShallowCopy(vtkSDFScene* other);

  ///@{
  /** The scene's SDF (required in files). SetSDF() sets the tree's time to the scene's. */
  void SetSDF(vtkSDFNode* node);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /** Time of the expressions; SetTime() propagates to SDF and ColorSDF. */
  void SetTime(double t);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /** Directory against which relative prop paths are resolved (see GetPropFullPath()). */
  vtkSetStdStringFromCharMacro(BaseDirectory);
  vtkGetCharFromStdStringMacro(BaseDirectory);
  ///@}

  ///@{
  /**
   * Camera ("camera"). Without one (HasCamera false) the renderer resets the camera to
   * the scene's bounds.
   */
  vtkSetMacro(HasCamera, bool);
  vtkGetMacro(HasCamera, bool);
  vtkBooleanMacro(HasCamera, bool);
  vtkSetVector3Macro(CameraPosition, double);
  vtkGetVector3Macro(CameraPosition, double);
  vtkSetVector3Macro(CameraFocalPoint, double);
  vtkGetVector3Macro(CameraFocalPoint, double);
  vtkSetVector3Macro(CameraViewUp, double);
  vtkGetVector3Macro(CameraViewUp, double);
  vtkSetClampMacro(CameraViewAngle, double, 0.00000001, 179.0);
  vtkGetMacro(CameraViewAngle, double);
  vtkSetMacro(CameraParallelProjection, bool);
  vtkGetMacro(CameraParallelProjection, bool);
  vtkBooleanMacro(CameraParallelProjection, bool);
  /** The parallel scale; setting it (or reading "parallelScale") marks it as given. */
  void SetCameraParallelScale(double scale);
  vtkGetMacro(CameraParallelScale, double);
  /** Whether the scene gives the parallel scale (written only then, or for a parallel camera). */
  vtkGetMacro(HasCameraParallelScale, bool);
  ///@}

  ///@{
  /**
   * Lights ("lights"). AddLight() returns the new light's index; its defaults are
   * vtkLight's (position 0, 0, 1, focal point 0, 0, 0, white, intensity 1, directional,
   * cone angle 30). Indices out of range are reported and ignored.
   */
  int AddLight(int type);
  void RemoveAllLights();
  int GetNumberOfLights();
  int GetLightType(int i);
  void SetLightType(int i, int type);
  void GetLightPosition(int i, double p[3]);
  void SetLightPosition(int i, double x, double y, double z);
  void GetLightFocalPoint(int i, double p[3]);
  void SetLightFocalPoint(int i, double x, double y, double z);
  void GetLightColor(int i, double c[3]);
  void SetLightColor(int i, double r, double g, double b);
  double GetLightIntensity(int i);
  void SetLightIntensity(int i, double v);
  bool GetLightPositional(int i);
  void SetLightPositional(int i, bool v);
  double GetLightConeAngle(int i);
  void SetLightConeAngle(int i, double v);
  /** "headlight", "camera" or "scene". */
  static const char* GetLightTypeAsString(int type);
  ///@}

  ///@{
  /** Whether the renderer adds a vtkLightKit ("render": {"lightKit": true}). */
  vtkSetMacro(LightKit, bool);
  vtkGetMacro(LightKit, bool);
  vtkBooleanMacro(LightKit, bool);
  ///@}

  ///@{
  /** The SDF actor's material ("material"); defaults are vtkProperty's. */
  vtkSetVector3Macro(MaterialColor, double);
  vtkGetVector3Macro(MaterialColor, double);
  vtkSetClampMacro(Ambient, double, 0.0, 1.0);
  vtkGetMacro(Ambient, double);
  vtkSetClampMacro(Diffuse, double, 0.0, 1.0);
  vtkGetMacro(Diffuse, double);
  vtkSetClampMacro(Specular, double, 0.0, 1.0);
  vtkGetMacro(Specular, double);
  vtkSetClampMacro(SpecularPower, double, 0.0, 128.0);
  vtkGetMacro(SpecularPower, double);
  vtkSetClampMacro(Opacity, double, 0.0, 1.0);
  vtkGetMacro(Opacity, double);
  ///@}

  ///@{
  /** Colouring ("coloring"): mode, the second SDF of distance colouring, scalar range. */
  vtkSetClampMacro(ColoringMode, int, SOLID_COLORING, DISTANCE_COLORING);
  vtkGetMacro(ColoringMode, int);
  /** "solid", "nodes", "steps" or "distance". */
  static const char* GetColoringModeAsString(int mode);
  const char* GetColoringModeAsString() { return GetColoringModeAsString(this->ColoringMode); }
  void SetColorSDF(vtkSDFNode* node);
  vtkGetObjectMacro(ColorSDF, vtkSDFNode);
  vtkSetVector2Macro(ScalarRange, double);
  vtkGetVector2Macro(ScalarRange, double);
  ///@}

  ///@{
  /** Render settings ("render"). */
  vtkSetVector2Macro(Size, int);
  vtkGetVector2Macro(Size, int);
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  /** Soft shadows traced through the SDF (the SDF on itself): "shadows" true, soft, both. */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  /**
   * Shadow maps (VTK's vtkShadowMapPass), across the SDF and the props: "shadows" map or
   * both. Needs a scene light that is not a headlight.
   */
  vtkSetMacro(ShadowMaps, bool);
  vtkGetMacro(ShadowMaps, bool);
  vtkBooleanMacro(ShadowMaps, bool);
  /**
   * The box to trace ("render": {"bounds": [xmin, xmax, ymin, ymax, zmin, zmax]}), given
   * to vtkSDFMapper::SetProxyBounds; empty (the default): the SDF's own bounds, or the
   * view for an unbounded SDF.
   */
  vtkSetVector6Macro(RenderBounds, double);
  vtkGetVector6Macro(RenderBounds, double);
  vtkSetMacro(AmbientOcclusion, bool);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkBooleanMacro(AmbientOcclusion, bool);
  vtkSetClampMacro(MaxSteps, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaxSteps, int);
  ///@}

  ///@{
  /**
   * Polydata props ("props") drawn with the SDF. AddProp() returns the new prop's index.
   * Plane: center, normal, size (x, y; the third component is unused), resolution.
   * Sphere: center, radius, resolution. Cube: center, size (edge lengths). Cylinder:
   * center, radius, height, normal (its axis), resolution. File: path (.vtp, .vtk, .stl,
   * .ply, .obj); GetPropFullPath() resolves a relative path against BaseDirectory.
   * All: color, opacity.
   */
  int AddProp(int type);
  void RemoveAllProps();
  int GetNumberOfProps();
  int GetPropType(int i);
  /** "plane", "sphere", "cube", "cylinder" or "file". */
  static const char* GetPropTypeAsString(int type);
  void GetPropCenter(int i, double c[3]);
  void SetPropCenter(int i, double x, double y, double z);
  void GetPropNormal(int i, double n[3]);
  void SetPropNormal(int i, double x, double y, double z);
  void GetPropSize(int i, double s[3]);
  void SetPropSize(int i, double x, double y, double z);
  double GetPropRadius(int i);
  void SetPropRadius(int i, double v);
  double GetPropHeight(int i);
  void SetPropHeight(int i, double v);
  int GetPropResolution(int i);
  void SetPropResolution(int i, int v);
  const char* GetPropPath(int i);
  void SetPropPath(int i, const char* path);
  std::string GetPropFullPath(int i);
  void GetPropColor(int i, double c[3]);
  void SetPropColor(int i, double r, double g, double b);
  double GetPropOpacity(int i);
  void SetPropOpacity(int i, double v);
  ///@}

protected:
  vtkSDFScene();
  ~vtkSDFScene() override;

  bool Fail(const std::string& message);

  vtkSDFNode* SDF = nullptr;
  vtkSDFNode* ColorSDF = nullptr;
  double Time = 0.0;
  std::string BaseDirectory;

  bool HasCamera = false;
  double CameraPosition[3] = { 0.0, 0.0, 1.0 };
  double CameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double CameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double CameraViewAngle = 30.0;
  bool CameraParallelProjection = false;
  double CameraParallelScale = 1.0;
  bool HasCameraParallelScale = false;

  bool LightKit = false;

  double MaterialColor[3] = { 1.0, 1.0, 1.0 };
  double Ambient = 0.0;
  double Diffuse = 1.0;
  double Specular = 0.0;
  double SpecularPower = 1.0;
  double Opacity = 1.0;

  int ColoringMode = SOLID_COLORING;
  double ScalarRange[2] = { 0.0, 1.0 };

  int Size[2] = { 800, 600 };
  double Background[3] = { 0.32, 0.34, 0.43 };
  bool Shadows = false;
  bool ShadowMaps = false;
  double RenderBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  bool AmbientOcclusion = false;
  int MaxSteps = 256;

private:
  vtkSDFScene(const vtkSDFScene&) = delete;
  void operator=(const vtkSDFScene&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
