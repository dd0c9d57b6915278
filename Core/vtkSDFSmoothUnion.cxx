#include "vtkSDFSmoothUnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFSmoothUnion);

//------------------------------------------------------------------------------
vtkSDFSmoothUnion::vtkSDFSmoothUnion()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFSmoothUnion::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfSmoothUnion(a, b, this->OperatorParameter());
}

glm::vec4 vtkSDFSmoothUnion::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfSmoothUnionC(a, b, this->OperatorParameter());
}

//------------------------------------------------------------------------------
double vtkSDFSmoothUnion::GetBoundsPadding()
{
  // The smooth minimum lies at most radius/4 below min(a, b), and the children are
  // folded in one by one: with n children the surface may bulge out by (n - 1) radius/4.
  const double folds = std::max(static_cast<double>(this->Children.size()) - 1.0, 1.0);
  return 0.25 * folds * this->OperatorParameter();
}

//------------------------------------------------------------------------------
void vtkSDFSmoothUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFSmoothUnion::CombineBatch(float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFSmoothUnion::Combine(a[i], b[i]);
  }
}
