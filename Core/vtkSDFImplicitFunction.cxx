#include "vtkSDFImplicitFunction.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

vtkStandardNewMacro(vtkSDFImplicitFunction);
vtkCxxSetObjectMacro(vtkSDFImplicitFunction, Function, vtkImplicitFunction);

// Packed layout: lipschitz 0, regionMin 1-3, regionMax 4-6, then the texture coordinate
// map of the GPU grid: scale 7-9, offset 10-12.

vtkSDFImplicitFunction::vtkSDFImplicitFunction()
{
  this->AddParameter("lipschitz", 1.0, POSITIVE);
  this->AddParameter("regionMin", -1, -1, -1, ANY);
  this->AddParameter("regionMax", 1, 1, 1, ANY);
}

vtkSDFImplicitFunction::~vtkSDFImplicitFunction()
{
  this->SetFunction(nullptr);
  if (this->GpuGrid)
  {
    this->GpuGrid->Delete();
  }
}

void vtkSDFImplicitFunction::ComputeDerivedValues(std::vector<float>& packed)
{
  const glm::vec3 lo(packed[1], packed[2], packed[3]);
  const glm::vec3 hi(packed[4], packed[5], packed[6]);
  const int n = this->GpuResolution;
  // Point-centred samples: sample i of n sits at texture coordinate (i + 0.5) / n.
  for (int a = 0; a < 3; ++a)
  {
    const float extent = std::max(hi[a] - lo[a], 1e-30f);
    packed.push_back((n - 1.0f) / (n * extent));
  }
  for (int a = 0; a < 3; ++a)
  {
    packed.push_back(0.5f / n);
  }
  if (!this->Function)
  {
    return;
  }
  if (!this->GpuGrid)
  {
    this->GpuGrid = vtkImageData::New();
  }
  this->GpuGrid->SetDimensions(n, n, n);
  this->GpuGrid->SetOrigin(lo.x, lo.y, lo.z);
  this->GpuGrid->SetSpacing(
    (hi.x - lo.x) / (n - 1), (hi.y - lo.y) / (n - 1), (hi.z - lo.z) / (n - 1));
  vtkNew<vtkFloatArray> values;
  values->SetName("Distance");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  const double inv = 1.0 / packed[0];
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        double x[3];
        this->GpuGrid->GetPoint(id, x);
        values->SetValue(id++, static_cast<float>(this->Function->FunctionValue(x) * inv));
      }
    }
  }
  this->GpuGrid->GetPointData()->SetScalars(values);
}

vtkMTimeType vtkSDFImplicitFunction::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  return this->Function ? std::max(t, this->Function->GetMTime()) : t;
}

double vtkSDFImplicitFunction::GetLocalLipschitz()
{
  this->Update();
  return this->PackedFloat(0);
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
  this->Update();
  if (!this->GpuGrid)
  {
    vtkErrorMacro(<< "implicitFunction has no function to sample for the GPU");
    floatBody = "  return 1e30f;\n";
    return;
  }
  const int unit = w->AddTexture(this->GpuGrid);
  const std::string lo = w->UniformVec3(o + 1);
  const std::string hi = w->UniformVec3(o + 4);
  // Explicit LOD 0: no mipmaps, and derivatives are undefined inside the tracing loop.
  floatBody = "  vec3 q = clamp(p, " + lo + ", " + hi + ");\n  float g = textureLod(" +
    vtkSDFGLSLWriter::GetTextureName(unit) + ", (q - " + lo + ") * " + w->UniformVec3(o + 7) +
    " + " + w->UniformVec3(o + 10) + ", 0.0f).r;\n  return sdfClampToRegion(g, p, " + lo + ", " +
    hi + ", 1.0f);\n";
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
