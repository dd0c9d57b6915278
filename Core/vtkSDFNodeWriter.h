/**
 * @file   vtkSDFNodeWriter.h
 * @brief  A node tree as a JSON value (not installed); vtkSDFSceneIO::WriteNode() prints it.
 *
 * Output: an object with "type", the declared parameters in declaration order (a number
 * or an expression string per component), a kind's own keys (NodeJSONKind::Write()),
 * "color" when the node has its own, then "child" or "children". Reading it back with a
 * NodeReader gives the same tree.
 */
#ifndef vtkSDFNodeWriter_h
#define vtkSDFNodeWriter_h

#include "vtkSDFJSON.h"

class vtkSDFNode;

namespace sdftrace
{
/** The JSON of node and its subtree. */
json::Json NodeJson(vtkSDFNode* node);

/** Parameter `name` of node: its number or expression, an array of `size` of them. */
json::Json ParameterJson(vtkSDFNode* node, const char* name, int size);
}

#endif
