#include "vtkSDFBoolean.h"

#include "vtkObjectFactory.h"
#include "vtkSDFFoldDefinition.h"

vtkStandardNewMacro(vtkSDFBoolean);

vtkSDFBoolean::vtkSDFBoolean() = default;

namespace
{
using namespace sdftrace::glsl;
using sdftrace::SharedFold;

// In the order of vtkSDFBoolean::Operations.
const vtkSDFFoldNode::Operator Operators[] = {
  { "union", "sdfUnion", vtkSDFFoldNode::UNION_BOUNDS, 1, -1, vtkSDFFoldNode::UNORDERED_CULLING },
  { "intersection", "sdfIntersection", vtkSDFFoldNode::INTERSECTION_BOUNDS, 1, -1,
    vtkSDFFoldNode::NO_CULLING },
  { "difference", "sdfDifference", vtkSDFFoldNode::FIRST_CHILD_BOUNDS, 2, 2,
    vtkSDFFoldNode::SUBTRAHEND_CULLING },
};
using BooleanOperators = sdftrace::FoldOperators<SharedFold<&sdfUnion, &sdfUnionC>,
  SharedFold<&sdfIntersection, &sdfIntersectionC>, SharedFold<&sdfDifference, &sdfDifferenceC>>;
}

vtkSDFFoldDefinitionMacro(vtkSDFBoolean, BooleanOperators)

  //------------------------------------------------------------------------------
  const vtkSDFFoldNode::Operator* vtkSDFBoolean::GetOperators(int& count) const
{
  return OperatorTable(Operators, count);
}

//------------------------------------------------------------------------------
void vtkSDFBoolean::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
