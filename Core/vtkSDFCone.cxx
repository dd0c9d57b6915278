#include "vtkSDFCone.h"

#include "vtkSDFPrimitiveDefinition.h"

#include <algorithm>

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "cone",
  "A capped cone along Y about a centre: radius1 at the bottom (y = -halfHeight), radius2 at the "
  "top (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "halfHeight", 1, { 1 }, vtkSDFNode::POSITIVE },
    { "radius1", 1, { 1 }, vtkSDFNode::NON_NEGATIVE },
    { "radius2", 1, { 0 }, vtkSDFNode::NON_NEGATIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFCone, sdfCappedCone, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFCone::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  const float r = std::max(this->PackedFloat(4), this->PackedFloat(5));
  hi = glm::vec3(r, this->PackedFloat(3), r);
  lo = -hi;
  return true;
}
