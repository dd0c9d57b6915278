#include "vtkSDFSphere.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "sphere",
  "A sphere of a given radius about a centre (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "radius", 1, { 1 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFSphere, sdfSphere, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFSphere::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  const glm::vec3 r(this->PackedFloat(3));
  lo = -r;
  hi = r;
  return true;
}
