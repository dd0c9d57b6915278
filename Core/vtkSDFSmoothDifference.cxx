#include "vtkSDFSmoothDifference.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFSmoothDifference);

//------------------------------------------------------------------------------
vtkSDFSmoothDifference::vtkSDFSmoothDifference()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFSmoothDifference::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfSmoothDifference(a, b, this->OperatorParameter());
}

glm::vec4 vtkSDFSmoothDifference::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfSmoothDifferenceC(a, b, this->OperatorParameter());
}

//------------------------------------------------------------------------------
void vtkSDFSmoothDifference::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFSmoothDifference::CombineBatch(
  float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFSmoothDifference::Combine(a[i], b[i]);
  }
}
