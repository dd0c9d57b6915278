#include "vtkSDFPlane.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "plane",
  "The half space below the plane dot(p, n) = offset, n the normalized normal (exact distance; "
  "unbounded).",
  {
    { "normal", 3, { 0, 1, 0 }, vtkSDFNode::DIRECTION },
    { "offset", 1, { 0 }, vtkSDFNode::ANY },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFPlane, sdfPlane, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFPlane::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  (void)lo;
  (void)hi;
  return false;
}
