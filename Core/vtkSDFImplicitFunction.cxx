#include "vtkSDFImplicitFunction.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkSDFImplicitFunction);
vtkCxxSetObjectMacro(vtkSDFImplicitFunction, Function, vtkImplicitFunction);

// Packed layout: lipschitz 0, regionMin 1-3, regionMax 4-6, then the texture coordinate
// map of the GPU grid: scale 7-9, offset 10-12.

vtkSDFImplicitFunction::vtkSDFImplicitFunction()
{
  this->AddParameter("lipschitz", 0.0, NON_NEGATIVE);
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
  this->MeasuredSlope = 0.0;
  if (!this->Function)
  {
    packed[0] = packed[0] > 0.0f ? packed[0] : 1.0f;
    return;
  }
  vtkNew<vtkFloatArray> values;
  this->SampleFunction(lo, hi, values);
  this->MeasuredSlope = this->MeasureSlope(values);
  if (packed[0] <= 0.0f)
  {
    // Unset: the steepest slope sampled, with a margin for what lies between samples.
    packed[0] =
      static_cast<float>(this->MeasuredSlope > 0.0 ? LipschitzMargin() * this->MeasuredSlope : 1.0);
  }
  else if (this->MeasuredSlope > packed[0] * 1.001)
  {
    vtkWarningMacro(<< "implicitFunction: the function changes by up to " << this->MeasuredSlope
                    << " per unit length in its region, more than the given Lipschitz constant "
                    << packed[0]
                    << ": the tracer may step through its surface. Give at least that, or "
                       "leave lipschitz unset (0) to have it estimated.");
  }
  const float inv = 1.0f / packed[0];
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
  {
    values->SetValue(i, values->GetValue(i) * inv);
  }
  this->GpuGrid->GetPointData()->SetScalars(values);
}

void vtkSDFImplicitFunction::SampleFunction(
  const glm::vec3& lo, const glm::vec3& hi, vtkFloatArray* values)
{
  const int n = this->GpuResolution;
  if (!this->GpuGrid)
  {
    this->GpuGrid = vtkImageData::New();
  }
  this->GpuGrid->SetDimensions(n, n, n);
  this->GpuGrid->SetOrigin(lo.x, lo.y, lo.z);
  this->GpuGrid->SetSpacing(
    (hi.x - lo.x) / (n - 1), (hi.y - lo.y) / (n - 1), (hi.z - lo.z) / (n - 1));
  values->SetName("Distance");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  for (vtkIdType id = 0; id < values->GetNumberOfTuples(); ++id)
  {
    double x[3];
    this->GpuGrid->GetPoint(id, x);
    values->SetValue(id, static_cast<float>(this->Function->FunctionValue(x)));
  }
}

double vtkSDFImplicitFunction::MeasureSlope(vtkFloatArray* values)
{
  // The steepest of the function's gradients at the samples (its own FunctionGradient,
  // and central differences for functions whose gradient is missing or wrong, such as
  // vtkSuperquadric's) and of the differences between neighbouring samples.
  const int n = this->GpuResolution;
  const double* h = this->GpuGrid->GetSpacing();
  double slope = 0.0;
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i, ++id)
      {
        double x[3];
        double g[3];
        this->GpuGrid->GetPoint(id, x);
        this->Function->FunctionGradient(x, g);
        const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        slope = std::isfinite(gn) ? std::max(slope, gn) : slope;
        const double fd = this->DifferenceGradient(x, 1e-3 * std::min({ h[0], h[1], h[2] }));
        slope = std::isfinite(fd) ? std::max(slope, fd) : slope;
        const int index[3] = { i, j, k };
        const vtkIdType stride[3] = { 1, n, static_cast<vtkIdType>(n) * n };
        for (int a = 0; a < 3; ++a)
        {
          if (index[a] + 1 < n && h[a] > 0.0)
          {
            const double d = std::abs(values->GetValue(id + stride[a]) - values->GetValue(id));
            slope = std::isfinite(d) ? std::max(slope, d / h[a]) : slope;
          }
        }
      }
    }
  }
  return slope;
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

double vtkSDFImplicitFunction::DifferenceGradient(const double x[3], double step)
{
  double g2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    double lo[3] = { x[0], x[1], x[2] };
    double hi[3] = { x[0], x[1], x[2] };
    lo[a] -= step;
    hi[a] += step;
    const double d =
      (this->Function->FunctionValue(hi) - this->Function->FunctionValue(lo)) / (2.0 * step);
    g2 += d * d;
  }
  return std::sqrt(g2);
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
