// Helpers of the particle tests (see SDFParticleTestUtilities.h).
#include "SDFParticleTestUtilities.h"
#include "SDFTestNodes.h"
#include "SDFXDisplay.h"

#include "vtkCellArray.h"
#include "vtkFloatingPointExceptions.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkPNGWriter.h"

#include <cfenv>
#include <cstdlib>

namespace sdfptest
{

void PrepareProcess(bool gpu)
{
  vtkFloatingPointExceptions::Disable();
  std::feclearexcept(FE_ALL_EXCEPT);
  if (gpu)
  {
    sdftest::HoldXDisplay();
  }
}

//------------------------------------------------------------------------------
using sdftest::Box;
using sdftest::dvec3;
using sdftest::Plane;
using sdftest::Sphere;
using sdftest::With;
using sdftest::WithOp;

vtkSmartPointer<vtkSDFNode> FloorScene()
{
  return Plane(dvec3(0, 1, 0), 0);
}

vtkSmartPointer<vtkSDFNode> SphereOnFloorScene()
{
  return With<vtkSDFBoolean>({ FloorScene(), Sphere(dvec3(0, 0.5, 0), 0.5) });
}

vtkSmartPointer<vtkSDFNode> RoomScene(double half)
{
  return WithOp<vtkSDFBoolean>(vtkSDFBoolean::DIFFERENCE,
    { Box(dvec3(0, half, 0), dvec3(half + 0.2)), Box(dvec3(0, half, 0), dvec3(half)) });
}

vtkSmartPointer<vtkSDFNode> PlateScene(double halfThickness)
{
  return Box(dvec3(0, 0, 0), dvec3(2, halfThickness, 2));
}

vtkSmartPointer<vtkSDFNode> SlopeScene(double degrees)
{
  const double a = degrees * 3.14159265358979323846 / 180.0;
  return Plane(dvec3(-std::sin(a), std::cos(a), 0), 0);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> Seeds::ToPolyData() const
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkFloatArray> v;
  v->SetName("Velocity");
  v->SetNumberOfComponents(3);
  vtkNew<vtkFloatArray> r;
  r->SetName("Radius");
  for (size_t i = 0; i < this->Size(); ++i)
  {
    pts->InsertNextPoint(this->P[3 * i], this->P[3 * i + 1], this->P[3 * i + 2]);
    v->InsertNextTuple3(this->V[3 * i], this->V[3 * i + 1], this->V[3 * i + 2]);
    r->InsertNextValue(static_cast<float>(this->R[i]));
  }
  pd->SetPoints(pts);
  pd->GetPointData()->AddArray(v);
  pd->GetPointData()->AddArray(r);
  return pd;
}

Seeds& Seeds::RemoveOverlaps(vtkSDFNode* sdf)
{
  sdf->Update();
  Seeds kept;
  for (size_t i = 0; i < this->Size(); ++i)
  {
    const glm::vec3 p(this->P[3 * i], this->P[3 * i + 1], this->P[3 * i + 2]);
    if (sdf->Evaluate(p) >= this->R[i])
    {
      kept.Add(this->P[3 * i], this->P[3 * i + 1], this->P[3 * i + 2], this->V[3 * i],
        this->V[3 * i + 1], this->V[3 * i + 2], this->R[i]);
    }
  }
  *this = kept;
  return *this;
}

double Random01(unsigned int& state)
{
  state = state * 1664525u + 1013904223u;
  return (state >> 8) * (1.0 / 16777216.0);
}

//------------------------------------------------------------------------------
Balls Read(vtkSDFParticleFilter* filter)
{
  Balls b;
  vtkPolyData* out = filter->GetOutput();
  const vtkIdType n = out->GetNumberOfPoints();
  auto* v = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Velocity"));
  auto* r = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("Radius"));
  auto* id = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("Id"));
  if (n == 0 || !v || !r || !id)
  {
    return b;
  }
  auto* p = vtkFloatArray::SafeDownCast(out->GetPoints()->GetData());
  b.P.assign(p->GetPointer(0), p->GetPointer(0) + 3 * n);
  b.V.assign(v->GetPointer(0), v->GetPointer(0) + 3 * n);
  b.R.assign(r->GetPointer(0), r->GetPointer(0) + n);
  b.Id.assign(id->GetPointer(0), id->GetPointer(0) + n);
  if (out->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()))
  {
    b.Time = out->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP());
  }
  return b;
}

Balls StepTo(vtkSDFParticleFilter* filter, int k)
{
  const bool ok = filter->UpdateTimeStep(k * filter->GetTimeStep()) != 0;
  EXPECT_TRUE(ok) << "update to step " << k << " failed";
  return Read(filter);
}

double Energy(const Balls& b, size_t i, const double g[3], double floorY)
{
  double e = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    e += 0.5 * double(b.V[3 * i + c]) * b.V[3 * i + c];
  }
  e -= g[0] * b.P[3 * i] + g[1] * (b.P[3 * i + 1] - floorY) + g[2] * b.P[3 * i + 2];
  return e;
}

double MinimumClearance(const Balls& b, vtkSDFNode* sdf, size_t* worst)
{
  sdf->Update();
  double m = 1e30;
  for (size_t i = 0; i < b.Size(); ++i)
  {
    const glm::vec3 p(b.P[3 * i], b.P[3 * i + 1], b.P[3 * i + 2]);
    const double c = (sdf->Evaluate(p) - b.R[i]) / b.R[i];
    if (c < m)
    {
      m = c;
      if (worst)
      {
        *worst = i;
      }
    }
  }
  return m;
}

void WritePNG(const std::vector<unsigned char>& rgb, int w, int h, const std::string& name)
{
  vtkNew<vtkImageData> im;
  im->SetDimensions(w, h, 1);
  im->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::copy(rgb.begin(), rgb.end(), static_cast<unsigned char*>(im->GetScalarPointer()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(im);
  const std::string path = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/" + name + ".png";
  writer->SetFileName(path.c_str());
  writer->Write();
}

vtkSmartPointer<vtkSDFParticleFilter> MakeFilter(vtkSDFNode* sdf, bool gpu)
{
  auto f = vtkSmartPointer<vtkSDFParticleFilter>::New();
  f->SetSDF(sdf);
  f->SetUseGPU(gpu);
  f->SetTimeStep(1.0 / 60.0);
  f->SetSubSteps(4);
  f->SetNumberOfTimeSteps(600);
  return f;
}
}
