#include "vtkSDFTranslate.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFTranslate);

//------------------------------------------------------------------------------
vtkSDFTranslate::vtkSDFTranslate()
{
  this->AddParameter("offset", 0, 0, 0, ANY);
}

//------------------------------------------------------------------------------
glm::vec3 vtkSDFTranslate::MapPoint(const glm::vec3& p) const
{
  return p - this->PackedVec3(0);
}

std::string vtkSDFTranslate::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = p - " + w->UniformVec3(o) + ";\n";
}

//------------------------------------------------------------------------------
bool vtkSDFTranslate::ComputeBounds(double b[6])
{
  this->Update();
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(b))
  {
    return false;
  }
  const glm::vec3 t = this->PackedVec3(0);
  sdftrace::SetBox(b, sdftrace::BoxMin(b) + t, sdftrace::BoxMax(b) + t);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFTranslate::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
void vtkSDFTranslate::MapPoints(const glm::vec3* __restrict p, glm::vec3* __restrict q, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    q[i] = this->vtkSDFTranslate::MapPoint(p[i]);
  }
}
