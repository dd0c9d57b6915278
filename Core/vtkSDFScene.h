/**
 * @class   vtkSDFScene
 * @brief   A scene file in memory: the SDF node tree, the colour SDF, the time of their
 *          expressions, and the JSON of the sections that describe the renderer's world.
 *
 * Input: a scene JSON file or string (docs/scene-format.md), read with ReadFromFile() or
 * ReadFromString(); or a tree set with SetSDF() and sections set with SetSection().
 * Output: the SDF (GetSDF()), the colour SDF of distance colouring (GetColorSDF()), the
 * time, and the JSON text of the world sections ("camera", "lights", "material",
 * "coloring", "render", "props") as the file gives them. Core knows nothing of cameras
 * and lights: vtkSDFSceneImporter (SDFTrace::Rendering) checks those sections and applies
 * them to a render window, and vtkSDFSceneExporter writes a render window back.
 * WriteToString() and WriteToFile() give the JSON back: the trees and the time as they
 * are now, the sections as they were read or set. Files are written to a temporary file
 * and renamed, so a failed write never leaves a half-written scene.
 *
 * Reading checks the document, the scene keys, "time", "sdf" and "coloring"'s
 * "colorSDF". Errors name the JSON pointer of the fault (`/sdf/children/1/radius: must be
 * a positive number, got -1`), quote at most the first 60 characters of a value and are
 * valid UTF-8 (bytes that are not are written as \xNN); they go to vtkErrorMacro and to
 * GetLastError(). A failed read leaves the scene as it was.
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

  ///@{
  /**
   * Reads a scene; false on failure (see GetLastError()), the scene unchanged.
   * ReadFromFile() also sets BaseDirectory to the file's directory. A file larger than
   * GetMaximumFileSize() is refused without being read (a device or pipe such as
   * /dev/zero after one byte past it), and text nested deeper than 1024 brackets is
   * refused before it is parsed.
   */
  bool ReadFromString(const std::string& json);
  bool ReadFromFile(const char* path);
  ///@}

  /** Largest scene file ReadFromFile() reads: 64 MiB. */
  static vtkTypeInt64 GetMaximumFileSize() { return vtkTypeInt64(64) << 20; }

#ifndef __VTK_WRAP__
  /**
   * Reads a scene file's text as ReadFromFile() does, within GetMaximumFileSize(): an
   * empty string, or why it could not (the file name not included), for other readers
   * of scene files (vtkSDFSceneSource).
   */
  static std::string ReadSceneText(const char* path, std::string& text);
#endif

  ///@{
  /** Writes the scene as JSON; WriteToFile() replaces the file atomically. */
  std::string WriteToString();
  bool WriteToFile(const char* path);
  ///@}

  /** The last read or write error (empty after a success). */
  const char* GetLastError();

  ///@{
  /** The scene's SDF (required in files). SetSDF() sets the tree's time to the scene's. */
  void SetSDF(vtkSDFNode* node);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /**
   * The second SDF of distance colouring ("coloring": {"colorSDF": ...}); written back
   * into the "coloring" section. SetColorSDF() sets the tree's time to the scene's.
   */
  void SetColorSDF(vtkSDFNode* node);
  vtkGetObjectMacro(ColorSDF, vtkSDFNode);
  ///@}

  ///@{
  /** Time of the expressions; SetTime() propagates to SDF and ColorSDF. */
  void SetTime(double t);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /** Directory against which relative file names of the scene are resolved. */
  vtkSetStdStringFromCharMacro(BaseDirectory);
  vtkGetCharFromStdStringMacro(BaseDirectory);
  /** `path` resolved against BaseDirectory (absolute paths and "" unchanged). */
  std::string GetFullPath(const std::string& path);
  ///@}

  ///@{
  /**
   * The JSON text (compact) of a world section ("camera", "lights", "material", "coloring",
   * "render" or "props"), "" when the scene has none. "coloring" holds its colorSDF as
   * ColorSDF writes it. SetSection() with "" removes the section; it fails (and changes
   * nothing) for another name, for text that is not JSON, or for a "coloring" whose
   * colorSDF is not a valid node, which becomes ColorSDF otherwise.
   */
  std::string GetSection(const char* name);
  bool SetSection(const char* name, const std::string& json);
  /** Whether name is one of the world sections. */
  static bool IsSectionName(const char* name);
  ///@}

protected:
  vtkSDFScene();
  ~vtkSDFScene() override;

  bool Fail(const std::string& message);

  vtkSDFNode* SDF = nullptr;
  vtkSDFNode* ColorSDF = nullptr;
  double Time = 0.0;
  std::string BaseDirectory;

private:
  vtkSDFScene(const vtkSDFScene&) = delete;
  void operator=(const vtkSDFScene&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
