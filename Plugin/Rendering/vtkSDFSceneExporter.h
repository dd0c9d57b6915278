/**
 * @class   vtkSDFSceneExporter
 * @brief   Writes a render window as an SDFTrace scene file, the way vtkExporter
 *          subclasses write OBJ or glTF; vtkSDFSceneImporter reads it back.
 *
 * Input: a render window (SetRenderWindow()) whose renderer (ActiveRenderer, or the first
 * one) holds an actor with a vtkSDFMapper given its tree by SetSDF(). Output: FileName, a
 * scene JSON file (docs/scene-format.md) with that mapper's tree, colour SDF, time,
 * colouring and tracing settings, the actor's vtkProperty as "material", the active
 * camera, the renderer's lights (the lights of an imported light kit as "lightKit"), the
 * background, the window size, shadow maps when the renderer uses
 * vtkSDFSceneImporter::UseShadowMaps(), and the other actors as props: those the importer
 * created as their original description (colour and opacity as the actor has them now),
 * any other polydata actor as a "file" prop, its polydata (in world coordinates) written
 * beside the JSON as <name>-prop<i>.vtp. The sections are written from the same field
 * tables the importer reads (vtkSDFSceneSections.h).
 *
 * Only one SDF actor fits a scene file: the first is written, the others are reported by
 * a warning, as are actors that are neither SDF nor polydata. Errors (no SDF actor, an
 * unwritable file) go to vtkErrorMacro and GetLastError(); the JSON is written to a
 * temporary file and renamed.
 *
 * Example: Testing/Rendering/TestSDFSceneImporter.cxx
 */
#ifndef vtkSDFSceneExporter_h
#define vtkSDFSceneExporter_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkExporter.h"

#include <string> // std::string

class vtkActor;
class vtkRenderer;
class vtkSDFScene;

class SDFTRACERENDERING_EXPORT vtkSDFSceneExporter : public vtkExporter
{
public:
  static vtkSDFSceneExporter* New();
  vtkTypeMacro(vtkSDFSceneExporter, vtkExporter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The scene file to write. */
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  /** The last error (empty after a successful Write()). */
  const char* GetLastError() { return this->LastError.c_str(); }

protected:
  vtkSDFSceneExporter() = default;
  ~vtkSDFSceneExporter() override = default;

  void WriteData() override;

  bool Fail(const std::string& message);
  vtkRenderer* FindRenderer();
  void WriteLights(vtkRenderer* ren, vtkSDFScene* scene, bool& lightKit);
  bool WriteProps(vtkRenderer* ren, vtkActor* sdfActor, vtkSDFScene* scene);

  std::string FileName;
  std::string LastError;

private:
  vtkSDFSceneExporter(const vtkSDFSceneExporter&) = delete;
  void operator=(const vtkSDFSceneExporter&) = delete;
};

#endif
