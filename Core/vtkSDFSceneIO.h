/**
 * @class   vtkSDFSceneIO
 * @brief   Reads and writes SDF node trees as JSON.
 *
 * Input of ReadNode(): JSON text of one node, e.g.
 * `{"type": "twist", "rate": "sin(4*t)/10", "child": {"type": "sphere", "radius": 3}}`.
 * Output: a new node tree (the caller owns the reference), or nullptr and an error that
 * names the JSON pointer of the fault, e.g.
 * `/sdf/children/1/radius: must be a positive number, got -1`.
 * WriteNode() is the inverse; writing what was read gives the same text again.
 *
 * A node object holds "type", its parameters by name (a number or a time expression
 * string per component; vec3 parameters as arrays of 3), an optional "color" [r, g, b],
 * and "child" (nodes with exactly one child) or "children" (operators). Blobs keep their
 * centres in "centers": [[x, y, z], ...]. Missing parameters keep their defaults; unknown
 * keys are errors. The whole format is in docs/scene-format.md; vtkSDFScene uses this
 * class for the "sdf" of a scene file.
 *
 * Bad input never reaches VTK's output window: errors of the nodes and of
 * vtkFunctionParser raised while reading are caught and reported through `error`.
 *
 * Example: Examples/scenes/csg.json
 */
#ifndef vtkSDFSceneIO_h
#define vtkSDFSceneIO_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"
#include "vtkSDFClassMacros.h" // vtkSDFObjectClassMacro

#include <string> // std::string

class vtkFieldData;
class vtkSDFNode;

class SDFTRACECORE_EXPORT vtkSDFSceneIO : public vtkObject
{
  vtkSDFObjectClassMacro(vtkSDFSceneIO);

public:
  ///@{
  /**
   * Reads a node tree from JSON text. Returns nullptr and fills `error` on failure.
   * `path` is the JSON pointer of the node inside a larger document (e.g. "/sdf"); it
   * prefixes the error paths. Expressions are checked and evaluated at `time`.
   */
  VTK_NEWINSTANCE static vtkSDFNode* ReadNode(const std::string& json, std::string& error);
  VTK_NEWINSTANCE static vtkSDFNode* ReadNode(
    const std::string& json, std::string& error, const std::string& path, double time);
  ///@}

  /**
   * As above; "grid" nodes (`{"type": "grid", "field": "SDFGrid0"}`) take their image
   * from the arrays of `arrays` they name (vtkSDFGrid::ReadFieldArrays()), usually the
   * field data that carries the JSON. Without `arrays` a grid node is an error.
   */
  VTK_NEWINSTANCE static vtkSDFNode* ReadNode(const std::string& json, std::string& error,
    const std::string& path, double time, vtkFieldData* arrays);

  /** Writes a node tree as pretty JSON (two-space indent, short arrays on one line). */
  static std::string WriteNode(vtkSDFNode* node);

  /**
   * Re-indents JSON text the way WriteNode() does, keeping the order of keys; returns
   * the text unchanged when it is not valid JSON. vtkSDFScene formats scene files so.
   */
  static std::string FormatJSON(const std::string& json);

  /** Deepest node nesting ReadNode() accepts (deeper input is an error, not a crash). */
  static int GetMaximumDepth() { return 256; }
};

#endif
