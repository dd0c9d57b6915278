#include "vtkSDFDifference.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFDifference);

//------------------------------------------------------------------------------
vtkSDFDifference::vtkSDFDifference() = default;

//------------------------------------------------------------------------------
float vtkSDFDifference::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfDifference(a, b);
}

glm::vec4 vtkSDFDifference::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfDifferenceC(a, b);
}

//------------------------------------------------------------------------------
void vtkSDFDifference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFDifference::CombineBatch(float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFDifference::Combine(a[i], b[i]);
  }
}
