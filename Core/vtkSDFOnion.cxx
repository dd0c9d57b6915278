#include "vtkSDFOnion.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFOnion);

//------------------------------------------------------------------------------
vtkSDFOnion::vtkSDFOnion()
{
  this->AddParameter("thickness", 0.1, POSITIVE);
}

//------------------------------------------------------------------------------
float vtkSDFOnion::MapDistance(float d, const glm::vec3&) const
{
  using namespace sdftrace::glsl;
  return sdfOnion(d, this->PackedFloat(0));
}

std::string vtkSDFOnion::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "sdfOnion(d, " + w->Uniform(o) + ")";
}

//------------------------------------------------------------------------------
bool vtkSDFOnion::ComputeBounds(double b[6])
{
  this->Update();
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(b))
  {
    return false;
  }
  sdftrace::PadBox(b, this->PackedFloat(0));
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFOnion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFOnion::MapDistances(float* __restrict d, const glm::vec3* __restrict p, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFOnion::MapDistance(d[i], p[i]);
  }
}
