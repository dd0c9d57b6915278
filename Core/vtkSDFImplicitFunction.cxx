#include "vtkSDFImplicitFunction.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

vtkStandardNewMacro(vtkSDFImplicitFunction);
vtkCxxSetObjectMacro(vtkSDFImplicitFunction, Function, vtkImplicitFunction);

// Packed layout: lipschitz 0, regionMin 1-3, regionMax 4-6.

vtkSDFImplicitFunction::vtkSDFImplicitFunction()
{
  this->AddParameter("lipschitz", 1.0, POSITIVE);
  this->AddParameter("regionMin", -1, -1, -1, ANY);
  this->AddParameter("regionMax", 1, 1, 1, ANY);
}

vtkSDFImplicitFunction::~vtkSDFImplicitFunction()
{
  this->SetFunction(nullptr);
}

vtkMTimeType vtkSDFImplicitFunction::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Function ? std::max(t, this->Function->GetMTime()) : t;
}

void vtkSDFImplicitFunction::SetRegion(const double b[6])
{
  this->SetParameter("regionMin", b[0], b[2], b[4]);
  this->SetParameter("regionMax", b[1], b[3], b[5]);
}

float vtkSDFImplicitFunction::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  const vec3 lo = this->PackedVec3(1);
  const vec3 hi = this->PackedVec3(4);
  const vec3 pc = clamp(p, lo, hi);
  double x[3] = { pc.x, pc.y, pc.z };
  // FunctionValue applies the function's own Transform, as VTK's filters do.
  const double f = this->Function ? this->Function->FunctionValue(x) : 1e30;
  return sdfClampToRegion(static_cast<float>(f / this->PackedFloat(0)), p, lo, hi, 1.0f);
}

void vtkSDFImplicitFunction::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  vtkErrorMacro(<< "implicitFunction has no GPU form: convert VTK functions with "
                   "vtkSDFFromImplicitFunction, or sample it into a grid");
  // The region box keeps the shader valid and shows where the function would be.
  floatBody = "  return sdfBox(p - 0.5f * (" + w->UniformVec3(o + 1) + " + " +
    w->UniformVec3(o + 4) + "), 0.5f * (" + w->UniformVec3(o + 4) + " - " + w->UniformVec3(o + 1) +
    "));\n";
}

bool vtkSDFImplicitFunction::ComputeBounds(double b[6])
{
  this->Update();
  sdftrace::SetBox(b, this->PackedVec3(1), this->PackedVec3(4));
  return this->Function != nullptr;
}

void vtkSDFImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Function: " << this->Function << "\n";
}
