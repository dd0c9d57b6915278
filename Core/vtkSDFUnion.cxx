#include "vtkSDFUnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFUnion);

//------------------------------------------------------------------------------
vtkSDFUnion::vtkSDFUnion() = default;

//------------------------------------------------------------------------------
float vtkSDFUnion::Combine(float a, float b) const
{
  return sdftrace::glsl::sdfUnion(a, b);
}

glm::vec4 vtkSDFUnion::CombineColor(const glm::vec4& a, const glm::vec4& b) const
{
  return sdftrace::glsl::sdfUnionC(a, b);
}

//------------------------------------------------------------------------------
void vtkSDFUnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
