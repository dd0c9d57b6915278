#include "vtkSDFCapsule.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "capsule",
  "A capsule: the points within radius of the segment pointA-pointB (exact distance).",
  {
    { "pointA", 3, { 0, -1, 0 }, vtkSDFNode::ANY },
    { "pointB", 3, { 0, 1, 0 }, vtkSDFNode::ANY },
    { "radius", 1, { 0.5 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFCapsule, sdfCapsule, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFCapsule::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  const glm::vec3 a = this->PackedVec3(0);
  const glm::vec3 b = this->PackedVec3(3);
  const glm::vec3 r(this->PackedFloat(6));
  lo = glm::min(a, b) - r;
  hi = glm::max(a, b) + r;
  return true;
}
