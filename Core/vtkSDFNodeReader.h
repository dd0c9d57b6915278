/**
 * @file   vtkSDFNodeReader.h
 * @brief  Builds a node tree from parsed JSON (not installed); vtkSDFSceneIO::ReadNode()
 *         and vtkSDFScene read through it.
 *
 * Input: a parsed node object, the JSON pointer it sits at, the time of the expressions
 * and the field data that holds grid values (may be null). Output: the tree, or nullptr
 * and the first fault, "<JSON pointer>: <message>". Each node's type, parameters, colour
 * and children are read here; a kind's other keys by its NodeJSONKind
 * (vtkSDFNodeJSONKind.h), which calls back into Fail() and ReadParameter().
 */
#ifndef vtkSDFNodeReader_h
#define vtkSDFNodeReader_h

#include "vtkSDFErrorCatcher.h"
#include "vtkSDFJSON.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkFieldData;
class vtkSDFNode;

namespace sdftrace
{
struct NodeJSONKind;

class NodeReader
{
public:
  NodeReader(double time, vtkFieldData* arrays);

  /** The node at `path` (depth: its nesting in the tree); nullptr after a Fail(). */
  vtkSmartPointer<vtkSDFNode> ReadNode(const json::Json& j, const std::string& path, int depth);

  /** Keeps the first fault as "<path>: <message>"; returns false. */
  bool Fail(const std::string& path, const std::string& message);

  /** Reads parameter `name` of node from j (a number, expression or array of them). */
  bool ReadParameter(
    vtkSDFNode* node, const std::string& name, const json::Json& j, const std::string& path);

  /** The field data that holds grid values, or nullptr. */
  vtkFieldData* GetArrays() const { return this->Arrays; }

  /** The first fault, or "". */
  const std::string& GetError() const { return this->Error; }

private:
  bool ReadKeys(vtkSDFNode* node, const NodeJSONKind& kind, const json::Json& j,
    const std::string& path, bool unary);
  bool ReadChildren(
    vtkSDFNode* node, const json::Json& j, const std::string& path, int depth, bool unary);
  bool ReadChildArray(vtkSDFNode* node, const json::Json& j, const std::string& path, int depth);
  bool CheckNode(vtkSDFNode* node, const NodeJSONKind& kind, const std::string& path);
  bool ReadColor(vtkSDFNode* node, const json::Json& j, const std::string& path);
  bool ReadComponent(vtkSDFNode* node, const std::string& name, int component, int constraint,
    const json::Json& j, const std::string& path);
  bool EvaluateExpression(const std::string& expression, double& value, std::string& reason);
  std::string Rejected();

  double Time;
  vtkFieldData* Arrays;
  ErrorCatcher Catcher;
  std::string Error;
};

/**
 * The tree of j read by a NodeReader, nullptr and `error` on failure; never throws.
 * The caller owns the tree.
 */
vtkSmartPointer<vtkSDFNode> ReadNodeTree(const json::Json& j, const std::string& path, double time,
  vtkFieldData* arrays, std::string& error);
}

#endif
