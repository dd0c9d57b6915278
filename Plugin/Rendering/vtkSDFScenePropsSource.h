/**
 * @class   vtkSDFScenePropsSource
 * @brief   Source of a scene file's props (its "props" meshes) as pipeline data, the
 *          companion of vtkSDFSceneSource.
 *
 * Input: none. The scene comes from SceneText (inline JSON) when it is set, else from
 * FileName, else the embedded default scene (vtkSDFDefaultScene), as for
 * vtkSDFSceneSource. The props are read by vtkSDFSceneImporter (ReadScene() and
 * LoadPropFiles()), so they are the meshes `sdftrace render` draws: a primitive prop's
 * vtkPlaneSource, vtkSphereSource, ... output, a file prop's mesh.
 *
 * Output: a vtkMultiBlockDataSet with one vtkPolyData block per prop, in the scene's
 * order, named "<type> <index>" (e.g. "plane 0"). Each block's field data holds
 * "PropColor" (3 doubles), "PropOpacity" (1 double) and "PropType" (the prop's "type"),
 * and its point data "PropRGBA", the colour and opacity as unsigned chars, the active
 * scalars (show them unmapped, e.g. ParaView's Map Scalars off, to see the scene's
 * colours). A scene without props gives an empty multiblock. Unreadable files, bad JSON
 * and bad props are errors (vtkErrorMacro, GetLastError()) with an empty output.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFScenePropsSource> props;
 * props->SetFileName("Examples/scenes/default.json");
 * props->Update(); // two blocks: the ground plane and the ball
 * @endcode
 * Tests: Testing/Rendering/TestSDFScenePropsSource.cxx, Testing/ParaView/test_scene.py
 */
#ifndef vtkSDFScenePropsSource_h
#define vtkSDFScenePropsSource_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkMultiBlockDataSetAlgorithm.h"

#include <string> // std::string

class SDFTRACERENDERING_EXPORT vtkSDFScenePropsSource : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkSDFScenePropsSource* New();
  vtkTypeMacro(vtkSDFScenePropsSource, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Scene file (JSON) read when SceneText is empty; its file props are relative to it. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Inline scene JSON; takes precedence over FileName when not empty. */
  vtkSetStdStringFromCharMacro(SceneText);
  vtkGetCharFromStdStringMacro(SceneText);
  ///@}

  /** The error of the last execution (empty after a success). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSDFScenePropsSource();
  ~vtkSDFScenePropsSource() override;

  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  std::string SceneText;
  std::string LastError;

private:
  vtkSDFScenePropsSource(const vtkSDFScenePropsSource&) = delete;
  void operator=(const vtkSDFScenePropsSource&) = delete;
};

#endif
