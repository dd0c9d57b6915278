#include "vtkSDFUnaryNode.h"

#include "vtkSDFGLSLWriter.h"

vtkSDFUnaryNode::vtkSDFUnaryNode() = default;
vtkSDFUnaryNode::~vtkSDFUnaryNode() = default;

double vtkSDFUnaryNode::GetLipschitz()
{
  return this->Children.empty() ? 1.0 : this->Children[0]->GetLipschitz();
}

float vtkSDFUnaryNode::Evaluate(const glm::vec3& p) const
{
  return this->MapDistance(this->Children[0]->Evaluate(this->MapPoint(p)), p);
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
  colorBody = point + "  vec4 c = " + children[0] + "c(q);\n  float d = c.x;\n  c.x = " +
    distance + ";\n  return c;\n";
}

void vtkSDFUnaryNode::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
