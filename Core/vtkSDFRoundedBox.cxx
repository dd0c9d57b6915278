#include "vtkSDFRoundedBox.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "roundedBox",
  "A box with rounded edges: half sizes size grown by the rounding radius (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "size", 3, { 1, 1, 1 }, vtkSDFNode::POSITIVE },
    { "radius", 1, { 0.1 }, vtkSDFNode::NON_NEGATIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFRoundedBox, sdfRoundedBox, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFRoundedBox::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  hi = this->PackedVec3(3) + glm::vec3(this->PackedFloat(6));
  lo = -hi;
  return true;
}
