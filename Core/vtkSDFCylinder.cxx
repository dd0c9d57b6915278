#include "vtkSDFCylinder.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "cylinder",
  "An infinite cylinder along Y through a centre (exact distance; unbounded).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "radius", 1, { 1 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFCylinder, sdfInfiniteCylinder, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFCylinder::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  (void)lo;
  (void)hi;
  return false;
}
