#include "vtkSDFNodeWriter.h"

#include "vtkSDFNode.h"
#include "vtkSDFNodeJSONKind.h"

namespace sdftrace
{
using json::Json;
using json::NumberJson;

Json ParameterJson(vtkSDFNode* node, const char* name, int size)
{
  Json items = Json::array();
  for (int c = 0; c < size; ++c)
  {
    const char* expression = node->GetParameterExpression(name, c);
    if (expression && *expression)
    {
      items.push_back(expression);
    }
    else
    {
      items.push_back(NumberJson(node->GetParameter(name, c)));
    }
  }
  return size == 1 ? items[0] : items;
}

Json NodeJson(vtkSDFNode* node)
{
  Json j = Json::object();
  j["type"] = node->GetNodeType();
  const NodeJSONKind& kind = FindNodeJSONKind(node->GetNodeType());
  for (int i = 0; i < node->GetNumberOfParameters(); ++i)
  {
    const char* name = node->GetParameterName(i);
    if (!kind.WritesParameter || !kind.WritesParameter(name))
    {
      j[name] = ParameterJson(node, name, node->GetParameterSize(i));
    }
  }
  if (kind.Write)
  {
    kind.Write(node, j);
  }
  if (node->GetHasColor())
  {
    const double* c = node->GetColor();
    j["color"] = Json::array({ NumberJson(c[0]), NumberJson(c[1]), NumberJson(c[2]) });
  }
  const int minChildren = node->GetMinimumNumberOfChildren();
  const int maxChildren = node->GetMaximumNumberOfChildren();
  if (minChildren == 1 && maxChildren == 1)
  {
    if (node->GetChild(0))
    {
      j["child"] = NodeJson(node->GetChild(0));
    }
  }
  else if (maxChildren != 0 || node->GetNumberOfChildren() > 0)
  {
    Json children = Json::array();
    for (int i = 0; i < node->GetNumberOfChildren(); ++i)
    {
      children.push_back(NodeJson(node->GetChild(i)));
    }
    j["children"] = children;
  }
  return j;
}
}
