#include "vtkSDFBlend.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFBlend);

//------------------------------------------------------------------------------
vtkSDFBlend::vtkSDFBlend()
{
  this->AddParameter("factor", 0.5, UNIT_INTERVAL);
}

//------------------------------------------------------------------------------
float vtkSDFBlend::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfBlend(a, b, this->OperatorParameter());
}

glm::vec4 vtkSDFBlend::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfBlendC(a, b, this->OperatorParameter());
}

//------------------------------------------------------------------------------
double vtkSDFBlend::GetLipschitz()
{
  // d/dx((1 - t) a + t b) = (1 - t) grad a + t grad b.
  this->Update();
  if (this->Children.size() < 2)
  {
    return 1.0;
  }
  const double t = this->OperatorParameter();
  return std::abs(1.0 - t) * this->Children[0]->GetLipschitz() +
    std::abs(t) * this->Children[1]->GetLipschitz();
}

//------------------------------------------------------------------------------
void vtkSDFBlend::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFBlend::CombineBatch(float* __restrict a, const float* __restrict b, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    a[i] = this->vtkSDFBlend::Combine(a[i], b[i]);
  }
}
