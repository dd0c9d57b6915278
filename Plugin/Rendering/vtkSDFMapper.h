/**
 * @class   vtkSDFMapper
 * @brief   Sphere-traces an SDF node tree inside VTK's OpenGL pipeline.
 *
 * Follows vtkOpenGLSphereMapper: the SDF's bounding box is drawn as proxy geometry with
 * front faces culled (so the camera may be inside it); the fragment shader builds the
 * ray in view coordinates (perspective or parallel), clips it to the box and the near
 * plane, sphere-traces the scene's emitted GLSL with a step divided by the Lipschitz
 * constant, and discards misses. Away from the surface the steps are over-relaxed by a
 * factor from the slope of the last two values (1.7 / (1 + beta), between 1 and 2, beta
 * the fall of the value per unit along the ray), each undone when the spheres at its ends
 * leave a gap; the first step and the one after the probes near the surface are plain.
 *
 * Hits: the tolerance is a distance in the scene, PixelTolerance (0.5) times the pixel
 * footprint at the point, and only says where to look closely. Within it the tracer
 * probes one tolerance ahead (and the middle and quarters of that gap where the two
 * spheres do not cover it, so a ray clipping an edge is caught) and, where the value
 * falls, at the secant's crossing up to two tolerances on (a grazing ray along a face).
 * A ray is a hit only where the value changes sign; the bracket is refined by regula
 * falsi to the zero crossing, whose depth is written. A ray that passes within the
 * tolerance without crossing (a silhouette) goes on, so silhouettes are where the surface
 * crosses the pixel centre, for distance bounds (twist, blobs) as for exact distances.
 * Limits: a chord through the solid shorter than a quarter of the tolerance may be
 * missed, and a surface that only touches a ray (no sign change, e.g. a zero-thickness
 * shell) is a hit within 1e-3 of the tolerance. The step cap (MaximumSteps) counts these
 * probes; a ray that reaches it is a miss.
 * On a hit it moves vertexVC and the normal to the hit and lets VTK's own light code
 * run, so headlights, light kits, positional and spot lights, vtkProperty materials and
 * vtkShadowMapPass apply as for a mesh; gl_FragDepth is written from the hit, so
 * polydata drawn before or after is occluded correctly by the depth test.
 *
 * Translucency: an actor whose opacity is below 1 is drawn in VTK's translucent pass and
 * composes with translucent and opaque meshes through depth peeling
 * (vtkDualDepthPeelingPass, what vtkRenderer::SetUseDepthPeeling(1) uses, and
 * vtkDepthPeelingPass) and vtkOrderIndependentTranslucentPass (the renderer's default
 * without depth peeling). Every surface layer along a ray takes part, as every layer of a
 * mesh does: a translucent sphere shows its back through its front. The mapper draws the
 * proxy once per layer a pass stage needs, each draw tracing to one zero crossing
 * (vtkSDFRenderPasses). Limits: peeling stops after vtkRenderer's MaximumNumberOfPeels
 * (two layers a peel), and what remains is blended nearest layer only; the
 * order-independent pass gets at most 2 x MaximumNumberOfPeels layers per pixel. VTK
 * 9.2's own limits apply as for meshes: dual depth peeling and FXAA need a window
 * without multisampling, and dual depth peeling composes only the nearest layer where
 * opaque geometry lies behind every translucent pixel (Plugin/Rendering/README.md).
 *
 * Wide scenes: a union of at least vtkSDFFoldNode::DataDrivenThreshold (16) primitives
 * of one kind with a centre and a box (spheres, boxes, tori, ...; not planes, not below
 * transforms) traces them as data: their packed parameters and a BVH over their boxes
 * go to one RGBA32F 2D texture (vtkSDFSceneShader), and the emitted GLSL walks the BVH
 * in a loop bounded by its node count instead of calling one function per child. The
 * source then does not grow with the children (10,000 spheres compile as fast as 100)
 * and a ray visits only the children whose box may hold a value below the best so far;
 * the values, and so the image, are the plain emission's (TestSDFMapperWideScenes,
 * TestSDFMapperDepth). Other children of the union are emitted as before; only the
 * largest group of one kind is data-driven. A parameter edit of a child re-uploads the
 * texture and recompiles nothing.
 *
 * Picking: the input's geometry is never what is drawn, and the mapper keeps it from the
 * pickers that intersect a mapper's input (vtkSDFFieldDataPass): vtkCellPicker and
 * vtkPointPicker never hit an SDF actor (use vtkSDFPicker for its true surface), while
 * vtkPicker picks it by its bounds as it picks any prop; vtkHardwareSelector and
 * vtkPropPicker select it by its traced pixels.
 *
 * Input: optional. Either SetSDF(node), or a vtkPolyData (e.g. from vtkSDFSceneSource)
 * whose field data holds the node tree as JSON in a string array named "SDF" (and
 * optionally the time in a double array "SDFTime"). Time: SetTime(), or the input's.
 * Example: Examples/Cxx/DefaultScene.cxx, Tools/sdftrace.cxx
 */
#ifndef vtkSDFMapper_h
#define vtkSDFMapper_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkOpenGLPolyDataMapper.h"

#include <string> // std::string

class vtkSDFFieldDataPass;
class vtkSDFNode;
class vtkSDFSceneShader;
class vtkPolyData;
class vtkMatrix4x4;
class vtkShaderProgram;

class SDFTRACERENDERING_EXPORT vtkSDFMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkSDFMapper* New();
  vtkTypeMacro(vtkSDFMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** How the surface is coloured. */
  enum ColoringModes
  {
    SOLID = 0,   ///< the actor's vtkProperty colour
    NODES = 1,   ///< per-node colours following the CSG
    STEPS = 2,   ///< sphere-tracing steps per pixel through the lookup table
    DISTANCE = 3 ///< the ColorSDF's value at the hit through the lookup table
  };

  ///@{
  /** The SDF to trace; overrides the input's. */
  virtual void SetSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /** Second SDF whose value at the hit colours the surface in DISTANCE mode. */
  virtual void SetColorSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(ColorSDF, vtkSDFNode);
  ///@}

  ///@{
  /** Time for time-dependent parameters (used unless the input carries one). */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /** Step cap per ray (default 256). */
  vtkSetClampMacro(MaximumSteps, int, 1, 100000);
  vtkGetMacro(MaximumSteps, int);
  ///@}

  ///@{
  /** Hit tolerance as a fraction of the pixel footprint (default 0.5). */
  vtkSetClampMacro(PixelTolerance, double, 1e-4, 10.0);
  vtkGetMacro(PixelTolerance, double);
  ///@}

  ///@{
  /**
   * Antialiased silhouettes in a multisampled framebuffer (a render window's
   * SetMultiSamples(n), VTK's default of 8): near a silhouette a ray is traced through
   * each sample position and the fragment covers the samples whose rays hit, as the
   * rasterizer covers a mesh's; the depth written is the pixel centre's hit (a sample's
   * where the centre misses). Pixels away from silhouettes cost four more evaluations of
   * the SDF and the normal; silhouettes cost one ray per sample. Default on; without a
   * multisampled framebuffer (shadow maps, selection, depth peeling) it does nothing.
   * Within one actor, a surface seen beside a nearer one in the same pixel takes the
   * nearer one's colour on its samples.
   */
  vtkSetMacro(MultisampleCoverage, bool);
  vtkGetMacro(MultisampleCoverage, bool);
  vtkBooleanMacro(MultisampleCoverage, bool);
  ///@}

  ///@{
  /** Soft shadows from the SDF toward each light (not the headlight); default off. */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  /** Penumbra sharpness k of the soft shadow (larger is harder; default 8). */
  vtkSetClampMacro(ShadowSoftness, double, 0.5, 256.0);
  vtkGetMacro(ShadowSoftness, double);
  ///@}

  ///@{
  /** Ambient occlusion from the SDF; default off. */
  vtkSetMacro(AmbientOcclusion, bool);
  vtkGetMacro(AmbientOcclusion, bool);
  vtkBooleanMacro(AmbientOcclusion, bool);
  /** Reach of the occlusion samples as a fraction of the bounds' diagonal (0.03). */
  vtkSetClampMacro(AmbientOcclusionScale, double, 1e-5, 1.0);
  vtkGetMacro(AmbientOcclusionScale, double);
  ///@}

  ///@{
  /** Colouring mode (ColoringModes). */
  vtkSetClampMacro(ColoringMode, int, SOLID, DISTANCE);
  vtkGetMacro(ColoringMode, int);
  void SetColoringModeToSolid() { this->SetColoringMode(SOLID); }
  void SetColoringModeToNodes() { this->SetColoringMode(NODES); }
  void SetColoringModeToSteps() { this->SetColoringMode(STEPS); }
  void SetColoringModeToDistance() { this->SetColoringMode(DISTANCE); }
  ///@}

  ///@{
  /**
   * Range mapped through the lookup table in STEPS and DISTANCE modes. An empty range
   * (the default) means [0, MaximumSteps] for steps and [-1, 1] for distances.
   */
  vtkSetVector2Macro(ColorRange, double);
  vtkGetVector2Macro(ColorRange, double);
  ///@}

  ///@{
  /**
   * Box to trace an unbounded SDF in (e.g. a plane), and a limit of a bounded one; empty
   * by default. Without it an unbounded SDF is traced to the far clipping plane through
   * a proxy that covers the view, and GetBounds() reports its bounded part (see
   * vtkSDFNode::ComputeFiniteBounds), or no bounds when nothing of it is bounded.
   */
  vtkSetVector6Macro(ProxyBounds, double);
  vtkGetVector6Macro(ProxyBounds, double);
  ///@}

  /**
   * The SDF's bounds (model coordinates), so VTK's clipping range is right; for an
   * unbounded SDF its bounded part (camera resets frame it; VTK's frustum culler may then
   * drop the actor when that part is out of view), or nullptr when no part is bounded.
   */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  ///@{
  /**
   * Off (default): the SDF's parameters are uniforms, so that editing one (a slider in
   * ParaView) recompiles nothing. On: the values that do not change with time are
   * literals in the shader (vtkSDFGLSLWriter::InlineConstants), which the GLSL compiler
   * folds; tracing is faster and every edit rebuilds the shader. For renders of a scene
   * that is not being edited: offscreen jobs, animations, benchmarks.
   */
  vtkSetMacro(InlineConstants, bool);
  vtkGetMacro(InlineConstants, bool);
  vtkBooleanMacro(InlineConstants, bool);
  ///@}

  /** The time the SDF was last bounded or drawn at: SetTime()'s, or the input's. */
  vtkGetMacro(EffectiveTime, double);

  /** Lipschitz constant the tracer divides by at the last render. */
  vtkGetMacro(LastLipschitz, double);

  /** The GLSL the last shader build used for the scene (for debugging). */
  const char* GetSceneSource() { return this->SceneSource.c_str(); }

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  void ReleaseGraphicsResources(vtkWindow* win) override;

  ///@{
  /**
   * The input (optional) is read through a vtkSDFFieldDataPass, so that GetInput()
   * holds the scene's field data without the input's geometry. Connections made through
   * SetInputData/SetInputConnection go to it.
   */
  using Superclass::SetInputConnection;
  void SetInputConnection(int port, vtkAlgorithmOutput* input) override;
  using Superclass::SetInputDataObject;
  void SetInputDataObject(int port, vtkDataObject* data) override;
  ///@}

  /** The SDF used for rendering: SetSDF's, else the input's (nullptr if none). */
  vtkSDFNode* GetEffectiveSDF();

protected:
  vtkSDFMapper();
  ~vtkSDFMapper() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;

  /** Updates the input and sets EffectiveTime: SetTime()'s, or the input's SDFTime. */
  void ResolveInputAndTime();
  /** Resolves the SDF and time, updates the proxy box; false (with an error) if none. */
  bool PrepareScene();
  bool ComputeSceneBounds(double bounds[6]);
  /** Reports an error unless it is the one reported last (cleared by a good frame). */
  void ReportError(const std::string& message);
  /** For an unbounded SDF: the proxy quad and the box from the camera's frustum. */
  void UpdateViewProxy(vtkRenderer* ren, vtkActor* actor);
  bool CheckOpenGL(vtkRenderer* ren);
  /** The framebuffer's sample positions and the inverse projection, for coverage. */
  void SetCoverageParameters(
    vtkShaderProgram* program, vtkMatrix4x4* vcdc, int w, int h, int x, int y);
  /** The input given by SetInputConnection/SetInputData, through InputPass; or none. */
  vtkPolyData* GetSceneInput();

  vtkSDFNode* SDF = nullptr;
  vtkSDFNode* ColorSDF = nullptr;
  vtkSDFNode* InputSDF = nullptr;
  std::string InputSDFText;
  // Grid nodes read their values from the input's field arrays: new arrays, new node.
  vtkMTimeType InputSDFFieldTime = 0;
  double Time = 0.0;
  double EffectiveTime = 0.0;
  int MaximumSteps = 256;
  double PixelTolerance = 0.5;
  bool MultisampleCoverage = true;
  bool Shadows = false;
  double ShadowSoftness = 8.0;
  bool AmbientOcclusion = false;
  double AmbientOcclusionScale = 0.03;
  int ColoringMode = SOLID;
  double ColorRange[2] = { 0.0, 0.0 };
  double ProxyBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  double SceneBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  double LastLipschitz = 1.0;
  bool InlineConstants = false;
  // The SDF is unbounded and no ProxyBounds is given: traced through the view's proxy.
  bool Unbounded = false;
  // The proxy is the view's quad (UpdateViewProxy) rather than the scene's box.
  bool ViewProxy = false;
  // Length that scales the shading offsets: the diagonal of the (bounded part's) box.
  double SceneScale = 0.0;
  std::string ReportedError;

  vtkPolyData* Proxy = nullptr;
  vtkSDFFieldDataPass* InputPass = nullptr;
  // The translucency stage (vtkSDFRenderPasses::Stages) of the last shader built, and
  // the layer (from the back or front, rank) the current draw selects.
  int LayerStage = 0;
  int LayerFromBack = 0;
  int LayerIndex = 0;
  // The scene's GLSL, sdfP and grid textures; the shader is built from its source version
  // BuiltSourceVersion.
  vtkSDFSceneShader* SceneShader = nullptr;
  unsigned long BuiltSourceVersion = 0;
  std::string SceneSource;
  vtkMatrix4x4* MCVC = nullptr;
  vtkMatrix4x4* VCMC = nullptr;
  bool OpenGLChecked = false;
  bool OpenGLOK = false;

private:
  vtkSDFMapper(const vtkSDFMapper&) = delete;
  void operator=(const vtkSDFMapper&) = delete;
};

#endif
