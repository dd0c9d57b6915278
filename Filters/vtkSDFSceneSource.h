/**
 * @class   vtkSDFSceneSource
 * @brief   Source of an SDF scene as pipeline data: the SDF's box carrying its JSON.
 *
 * Input: none. The scene comes from SceneText (inline JSON) when it is set, else from
 * FileName, else the embedded default scene (vtkSDFDefaultScene). The text may be a
 * whole scene file (docs/scene-format.md, with an "sdf" key) or a single node
 * (`{"type": "sphere", "radius": 1}`). Only the SDF of a scene is used: camera, lights
 * and props belong to the application rendering it (in ParaView, vtkSDFScenePropsSource
 * gives the props and the Python package's sdftrace.apply_scene_view the rest).
 *
 * Output: a vtkPolyData, the SDF's bounding box at the requested time (8 points, 12
 * triangles), whose field data holds "SDF", "SDFTime" and "SDFBounds" (see
 * vtkSDFFieldData); vtkSDFMapper, ParaView's "SDF Surface" representation and the
 * filters of this module read it. Pieces (UPDATE_PIECE_NUMBER) are slabs of the box.
 *
 * Time: when the SDF depends on time, RequestInformation advertises a TIME_RANGE as
 * long as TimeRange (default [0, 2 pi]) and, with NumberOfTimeSteps > 1, that many
 * evenly spaced TIME_STEPS, so ParaView's animation drives the time. With UseSceneTime
 * on (the default) the range starts at the scene file's "time" (0 for a single node):
 * the animation's first frame is the scene as `sdftrace render` draws it. With it off
 * the range is TimeRange itself. RequestData evaluates the expressions at
 * UPDATE_TIME_STEP when the request has one, else at the scene's "time" (UseSceneTime
 * on) or at Time.
 *
 * An unbounded SDF (e.g. a plane) needs ProxyBounds, the box to output; for a bounded
 * one ProxyBounds, when set, limits the box. Unreadable files and bad JSON are errors
 * (vtkErrorMacro, GetLastError()) with an empty output.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFSceneSource> source;
 * source->SetFileName("Examples/scenes/csg.json");
 * vtkNew<vtkSDFMapper> mapper;
 * mapper->SetInputConnection(source->GetOutputPort());
 * @endcode
 * Tests: Testing/Filters/TestSDFSources.cxx, Testing/ParaView/
 */
#ifndef vtkSDFSceneSource_h
#define vtkSDFSceneSource_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // std::string

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFSceneSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFSceneSource* New();
  vtkTypeMacro(vtkSDFSceneSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Scene file (JSON) read when SceneText is empty. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Inline scene or node JSON; takes precedence over FileName when not empty. */
  vtkSetStdStringFromCharMacro(SceneText);
  vtkGetCharFromStdStringMacro(SceneText);
  ///@}

  ///@{
  /** Time used when the request has no UPDATE_TIME_STEP and UseSceneTime is off. */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  /** Use the scene file's "time" when the request has none (default on). */
  vtkSetMacro(UseSceneTime, bool);
  vtkGetMacro(UseSceneTime, bool);
  vtkBooleanMacro(UseSceneTime, bool);
  ///@}

  ///@{
  /**
   * Time range of a time-dependent SDF (default [0, 2 pi]); with UseSceneTime on the
   * advertised range has its length and starts at the scene's "time".
   */
  vtkSetVector2Macro(TimeRange, double);
  vtkGetVector2Macro(TimeRange, double);
  /** Time steps advertised across the advertised range; 0 or 1 (the default 0): none. */
  vtkSetClampMacro(NumberOfTimeSteps, int, 0, 100000);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /** Box output for an unbounded SDF, and a limit of a bounded one; empty by default. */
  vtkSetVector6Macro(ProxyBounds, double);
  vtkGetVector6Macro(ProxyBounds, double);
  ///@}

  /** The error of the last execution (empty after a success). */
  const char* GetLastError() { return this->LastError.c_str(); }

  /**
   * The SDF of the last execution (nullptr before it or after an error); its time is
   * the output's.
   */
  vtkGetObjectMacro(SDF, vtkSDFNode);

  /** Whether the current scene depends on time (reads it; false on errors). */
  bool IsTimeDependent();

  /**
   * The time range RequestInformation advertises for a time-dependent SDF (after the
   * scene is read): TimeRange, moved to start at the scene's "time" with UseSceneTime
   * on. False when TimeRange is empty (its end before its start).
   */
  bool GetAdvertisedTimeRange(double range[2]);

protected:
  vtkSDFSceneSource();
  ~vtkSDFSceneSource() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /**
   * Reads the scene text (cached by content) into SDF; false with LastError set on
   * failure.
   */
  bool LoadScene();
  void SetSDF(vtkSDFNode* node);

  char* FileName = nullptr;
  std::string SceneText;
  double Time = 0.0;
  bool UseSceneTime = true;
  double TimeRange[2];
  int NumberOfTimeSteps = 0;
  double ProxyBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };

  vtkSDFNode* SDF = nullptr;
  double SceneTime = 0.0;
  std::string LoadedText;
  std::string LastError;

private:
  vtkSDFSceneSource(const vtkSDFSceneSource&) = delete;
  void operator=(const vtkSDFSceneSource&) = delete;
};

#endif
