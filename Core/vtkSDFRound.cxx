#include "vtkSDFRound.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFRound);

//------------------------------------------------------------------------------
vtkSDFRound::vtkSDFRound()
{
  this->AddParameter("radius", 0.1, NON_NEGATIVE);
}

//------------------------------------------------------------------------------
float vtkSDFRound::MapDistance(float d, const glm::vec3&) const
{
  using namespace sdftrace::glsl;
  return sdfRound(d, this->PackedFloat(0));
}

std::string vtkSDFRound::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "sdfRound(d, " + w->Uniform(o) + ")";
}

//------------------------------------------------------------------------------
bool vtkSDFRound::ComputeBounds(double b[6])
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
void vtkSDFRound::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFRound::MapDistances(float* __restrict d, const glm::vec3* __restrict p, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->vtkSDFRound::MapDistance(d[i], p[i]);
  }
}
