#include "vtkSDFIntersection.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFIntersection);

//------------------------------------------------------------------------------
vtkSDFIntersection::vtkSDFIntersection() = default;

//------------------------------------------------------------------------------
float vtkSDFIntersection::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfIntersection(a, b);
}

glm::vec4 vtkSDFIntersection::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfIntersectionC(a, b);
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFIntersection::CombineBatch(float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFIntersection::Combine(a[i], b[i]);
  }
}
