#include "vtkSDFCappedCylinder.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "cappedCylinder",
  "A cylinder along Y about a centre, of a radius and a half height (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "radius", 1, { 1 }, vtkSDFNode::POSITIVE },
    { "halfHeight", 1, { 1 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFCappedCylinder, sdfCappedCylinder, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFCappedCylinder::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  hi = glm::vec3(this->PackedFloat(3), this->PackedFloat(4), this->PackedFloat(3));
  lo = -hi;
  return true;
}
