#include "vtkSDFHexPrism.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "hexPrism",
  "A hexagonal prism along Y about a centre: radius from the axis to the middle of a side, "
  "halfHeight along Y (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "radius", 1, { 1 }, vtkSDFNode::POSITIVE },
    { "halfHeight", 1, { 1 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFHexPrism, sdfHexPrism, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFHexPrism::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  // The corners lie 2 / sqrt(3) times the apothem from the axis, two of them on +-X.
  const float c = 1.15470054f * this->PackedFloat(3);
  hi = glm::vec3(c, this->PackedFloat(4), this->PackedFloat(3));
  lo = -hi;
  return true;
}
