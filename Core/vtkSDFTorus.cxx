#include "vtkSDFTorus.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "torus",
  "A torus about the Y axis: majorRadius from the centre to the tube centre, minorRadius of the "
  "tube (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "majorRadius", 1, { 1 }, vtkSDFNode::POSITIVE },
    { "minorRadius", 1, { 0.25 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFTorus, sdfTorus, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFTorus::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  const float r = this->PackedFloat(4);
  const float R = this->PackedFloat(3) + r;
  hi = glm::vec3(R, r, R);
  lo = -hi;
  return true;
}
