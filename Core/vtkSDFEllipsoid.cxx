#include "vtkSDFEllipsoid.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "ellipsoid",
  "An axis-aligned ellipsoid about a centre with semi-axes radii (a bound, Lipschitz 1).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "radii", 3, { 1, 0.5, 0.25 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFEllipsoid, sdfEllipsoid, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFEllipsoid::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  hi = this->PackedVec3(3);
  lo = -hi;
  return true;
}
