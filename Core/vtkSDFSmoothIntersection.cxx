#include "vtkSDFSmoothIntersection.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFSmoothIntersection);

//------------------------------------------------------------------------------
vtkSDFSmoothIntersection::vtkSDFSmoothIntersection()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFSmoothIntersection::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfSmoothIntersection(a, b, this->OperatorParameter());
}

glm::vec4 vtkSDFSmoothIntersection::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfSmoothIntersectionC(a, b, this->OperatorParameter());
}

//------------------------------------------------------------------------------
void vtkSDFSmoothIntersection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFSmoothIntersection::CombineBatch(
  float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFSmoothIntersection::Combine(a[i], b[i]);
  }
}
