#include "vtkSDFBox.h"

#include "vtkSDFPrimitiveDefinition.h"

namespace
{
const vtkSDFPrimitiveDeclaration Declaration = { "box",
  "An axis-aligned box about a centre; size holds its half sizes (exact distance).",
  {
    { "center", 3, { 0, 0, 0 }, vtkSDFNode::ANY },
    { "size", 3, { 1, 1, 1 }, vtkSDFNode::POSITIVE },
  } };
}

vtkSDFPrimitiveDefinitionMacro(vtkSDFBox, sdfBox, Declaration);

//------------------------------------------------------------------------------
bool vtkSDFBox::ComputeExtent(glm::vec3& lo, glm::vec3& hi) const
{
  hi = this->PackedVec3(3);
  lo = -hi;
  return true;
}
