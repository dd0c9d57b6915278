#include "vtkSDFUnaryNode.h"

#include "vtkSDFGLSLWriter.h"

vtkSDFUnaryNode::vtkSDFUnaryNode() = default;
vtkSDFUnaryNode::~vtkSDFUnaryNode() = default;

float vtkSDFUnaryNode::Evaluate(const glm::vec3& p) const
{
  return this->MapDistance(this->Children[0]->Evaluate(this->MapPoint(p)), p);
}

void vtkSDFUnaryNode::EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const
{
  vtkSDFPointBatch q;
  this->MapPoints(p, q, n);
  this->Children[0]->EvaluateLanes(q, d, n);
  this->MapDistances(d, p, n);
}

void vtkSDFUnaryNode::MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    q.Set(i, this->MapPoint(p.Get(i)));
  }
}

void vtkSDFUnaryNode::MapDistances(float* __restrict d, const vtkSDFPointBatch& p, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->MapDistance(d[i], p.Get(i));
  }
}

glm::vec4 vtkSDFUnaryNode::EvaluateChildrenColor(const glm::vec3& p) const
{
  glm::vec4 c = this->Children[0]->EvaluateColor(this->MapPoint(p));
  c.x = this->MapDistance(c.x, p);
  return c;
}

std::string vtkSDFUnaryNode::PointGLSL(vtkSDFGLSLWriter*, int)
{
  return "  vec3 q = p;\n";
}

std::string vtkSDFUnaryNode::DistanceGLSL(vtkSDFGLSLWriter*, int)
{
  return "d";
}

void vtkSDFUnaryNode::WriteGLSL(vtkSDFGLSLWriter* w, int o,
  const std::vector<std::string>& children, std::string& floatBody, std::string& colorBody)
{
  const std::string point = this->PointGLSL(w, o);
  const std::string distance = this->DistanceGLSL(w, o);
  floatBody = point + "  float d = " + children[0] + "(q);\n  return " + distance + ";\n";
  colorBody = point + "  vec4 c = " + children[0] + "c(q);\n  float d = c.x;\n  c.x = " + distance +
    ";\n  return c;\n";
}

void vtkSDFUnaryNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
