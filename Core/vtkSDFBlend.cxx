#include "vtkSDFBlend.h"

#include "vtkObjectFactory.h"
#include "vtkSDFFoldDefinition.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFBlend);

namespace
{
using BlendOperators = sdftrace::FoldOperators<
  sdftrace::SharedFold<&sdftrace::glsl::sdfBlend, &sdftrace::glsl::sdfBlendC>>;
}

vtkSDFFoldDefinitionMacro(vtkSDFBlend, BlendOperators)

  //------------------------------------------------------------------------------
  vtkSDFBlend::vtkSDFBlend()
{
  this->AddParameter("factor", 0.5, UNIT_INTERVAL);
}

//------------------------------------------------------------------------------
const vtkSDFFoldNode::Operator* vtkSDFBlend::GetOperators(int& count) const
{
  static const Operator blend = { "blend", "sdfBlend", UNION_BOUNDS, 2, 2, NO_CULLING };
  count = 1;
  return &blend;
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
