#include "vtkSDFSmoothBoolean.h"

#include "vtkObjectFactory.h"
#include "vtkSDFFoldDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFSmoothBoolean);

namespace
{
using namespace sdftrace::glsl;
using sdftrace::SharedFold;

// In the order of vtkSDFSmoothBoolean::Operations.
const vtkSDFFoldNode::Operator Operators[] = {
  { "smoothUnion", "sdfSmoothUnion", vtkSDFFoldNode::UNION_BOUNDS, 1, -1,
    vtkSDFFoldNode::MIN_CULLING },
  { "smoothIntersection", "sdfSmoothIntersection", vtkSDFFoldNode::INTERSECTION_BOUNDS, 1, -1,
    vtkSDFFoldNode::NO_CULLING },
  { "smoothDifference", "sdfSmoothDifference", vtkSDFFoldNode::FIRST_CHILD_BOUNDS, 2, 2,
    vtkSDFFoldNode::SUBTRAHEND_CULLING },
};
using SmoothOperators = sdftrace::FoldOperators<SharedFold<&sdfSmoothUnion, &sdfSmoothUnionC>,
  SharedFold<&sdfSmoothIntersection, &sdfSmoothIntersectionC>,
  SharedFold<&sdfSmoothDifference, &sdfSmoothDifferenceC>>;
}

vtkSDFFoldDefinitionMacro(vtkSDFSmoothBoolean, SmoothOperators)

  //------------------------------------------------------------------------------
  vtkSDFSmoothBoolean::vtkSDFSmoothBoolean()
{
  this->AddParameter("radius", 0.5, POSITIVE);
}

//------------------------------------------------------------------------------
const vtkSDFFoldNode::Operator* vtkSDFSmoothBoolean::GetOperators(int& count) const
{
  return OperatorTable(Operators, count);
}

//------------------------------------------------------------------------------
double vtkSDFSmoothBoolean::GetBoundsPadding()
{
  if (this->Operation != SMOOTH_UNION)
  {
    return 0.0;
  }
  // The smooth minimum lies at most radius/4 below min(a, b), and the children are
  // folded in one by one: with n children the surface may bulge out by (n - 1) radius/4.
  const double folds = std::max(static_cast<double>(this->Children.size()) - 1.0, 1.0);
  return 0.25 * folds * this->OperatorParameter();
}

//------------------------------------------------------------------------------
void vtkSDFSmoothBoolean::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
