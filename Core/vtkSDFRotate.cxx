#include "vtkSDFRotate.h"

#include "vtkSDFUnaryDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFRotate);

//------------------------------------------------------------------------------
vtkSDFRotate::vtkSDFRotate()
{
  this->AddParameter("axis", 0, 1, 0, ANY);
  this->AddParameter("angle", 0.0, ANY);
}

//------------------------------------------------------------------------------
void vtkSDFRotate::ComputeDerivedValues(std::vector<float>& packed)
{
  glm::vec3 axis(packed[0], packed[1], packed[2]);
  if (!(glm::length(axis) > 0.0f))
  {
    vtkErrorMacro(<< "rotate.axis must not be zero");
    axis = glm::vec3(0.0f, 1.0f, 0.0f);
  }
  // The domain is mapped by the inverse rotation.
  const float angle = glm::radians(packed[3]);
  sdftrace::PushMat3(packed, sdftrace::AxisAngle(axis, -angle));
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFRotate::MapPoint(const glm::vec3& p) const
{
  return sdftrace::ReadMat3(this->Packed, 4) * p;
}

std::string vtkSDFRotate::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = " + w->UniformMat3(o + 4) + " * p;\n";
}

//------------------------------------------------------------------------------
bool vtkSDFRotate::ComputeBounds(double b[6])
{
  if (!sdftrace::ComputeChildBounds(this, b))
  {
    return false;
  }
  const glm::mat3 forward = glm::transpose(sdftrace::ReadMat3(this->Packed, 4));
  double cb[6];
  std::copy(b, b + 6, cb);
  sdftrace::TransformBox(cb, forward, glm::vec3(0.0f), b);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFRotate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

vtkSDFUnaryPointBatchMacro(vtkSDFRotate);
