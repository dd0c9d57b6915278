#include "vtkSDFUnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFUnion);

//------------------------------------------------------------------------------
vtkSDFUnion::vtkSDFUnion() = default;

//------------------------------------------------------------------------------
float vtkSDFUnion::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfUnion(a, b);
}

glm::vec4 vtkSDFUnion::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfUnionC(a, b);
}

//------------------------------------------------------------------------------
void vtkSDFUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFUnion::CombineBatch(float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFUnion::Combine(a[i], b[i]);
  }
}
