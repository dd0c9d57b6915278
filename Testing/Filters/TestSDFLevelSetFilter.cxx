// Tests of vtkSDFLevelSetFilter: an image of sphere distances becomes SDF data whose
// grid node, read back through vtkSDFFieldData, is the trilinear interpolant of the
// image; the grid survives SDF filters downstream; bad images give VTK errors.
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "SDFFiltersTestUtilities.h"
#include "vtkSDFCombine.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFGrid.h"
#include "vtkSDFLevelSetFilter.h"
#include "vtkSDFNode.h"
#include "vtkSDFTransformFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
constexpr int N = 17;
constexpr double Lo = -1.6;
constexpr double H = 0.2;

// Distances |p| - 1 of the unit sphere at the points of a 17^3 grid over [-1.6, 1.6]^3.
vtkSmartPointer<vtkImageData> SphereImage(int components = 1)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(N, N, N);
  image->SetOrigin(Lo, Lo, Lo);
  image->SetSpacing(H, H, H);
  vtkNew<vtkDoubleArray> d;
  d->SetName("d");
  d->SetNumberOfComponents(components);
  d->SetNumberOfTuples(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    for (int c = 0; c < components; ++c)
    {
      d->SetComponent(id, c, std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0);
    }
  }
  image->GetPointData()->SetScalars(d);
  return image;
}

// The trilinear interpolant of f over the grid, computed here independently.
template <typename F>
double Trilinear(F f, const double p[3])
{
  int i[3];
  double w[3];
  for (int a = 0; a < 3; ++a)
  {
    const double u = (p[a] - Lo) / H;
    i[a] = std::min(N - 2, std::max(0, static_cast<int>(std::floor(u))));
    w[a] = u - i[a];
  }
  double v = 0.0;
  for (int c = 0; c < 8; ++c)
  {
    const int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
    const double x = Lo + (i[0] + dx) * H, y = Lo + (i[1] + dy) * H, z = Lo + (i[2] + dz) * H;
    v += (dx ? w[0] : 1 - w[0]) * (dy ? w[1] : 1 - w[1]) * (dz ? w[2] : 1 - w[2]) * f(x, y, z);
  }
  return v;
}

double SphereDistance(double x, double y, double z)
{
  return std::sqrt(x * x + y * y + z * z) - 1.0;
}

vtkSmartPointer<vtkSDFNode> ReadBack(vtkDataObject* data)
{
  std::string error;
  vtkSmartPointer<vtkSDFNode> node =
    vtk::TakeSmartPointer(vtkSDFFieldData::ReadNode(data, 0.0, error));
  EXPECT_TRUE(node) << error;
  return node;
}
}

TEST(SDFLevelSetFilter, GridNodeIsTheTrilinearInterpolant)
{
  vtkNew<vtkSDFLevelSetFilter> levelSet;
  levelSet->SetInputData(SphereImage());
  levelSet->Update();
  vtkPolyData* out = levelSet->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 8);
  double b[6];
  out->GetBounds(b);
  EXPECT_NEAR(b[0], Lo, 1e-6); // the grid's box is in floats
  EXPECT_NEAR(b[5], -Lo, 1e-6);
  EXPECT_NE(vtkSDFFieldData::GetSDFText(out).find("\"field\": \"SDFGrid0\""), std::string::npos)
    << vtkSDFFieldData::GetSDFText(out);
  ASSERT_TRUE(out->GetFieldData()->GetArray("SDFGrid0"));
  ASSERT_TRUE(out->GetFieldData()->GetArray("SDFGrid0Geometry"));

  vtkSmartPointer<vtkSDFNode> node = ReadBack(out);
  ASSERT_TRUE(node);
  ASSERT_TRUE(vtkSDFGrid::SafeDownCast(node));
  double maxTrilinear = 0.0;
  double maxSurface = 0.0;
  for (int k = 0; k < 200; ++k)
  {
    // Points spread over the box (deterministic), and points on the analytic sphere.
    double p[3] = { Lo + std::fmod(0.37 * k, 3.2), Lo + std::fmod(0.61 * k + 0.1, 3.2),
      Lo + std::fmod(0.83 * k + 0.2, 3.2) };
    maxTrilinear =
      std::max(maxTrilinear, std::abs(node->EvaluateFunction(p) - Trilinear(SphereDistance, p)));
    const double th = 0.1 * k, ph = 0.07 * k;
    double s[3] = { std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th) };
    maxSurface = std::max(maxSurface, std::abs(node->EvaluateFunction(s)));
  }
  EXPECT_LT(maxTrilinear, 1e-5);
  EXPECT_LT(maxSurface, H);
  EXPECT_GT(maxSurface, 0.0); // trilinear, not the analytic sphere
}

TEST(SDFLevelSetFilter, IsoValueAndNamedArray)
{
  auto image = SphereImage();
  vtkSmartPointer<vtkDataArray> dist = image->GetPointData()->GetScalars();
  dist->SetName("dist");
  vtkNew<vtkFloatArray> other; // active scalars that are not the distances
  other->SetName("other");
  other->SetNumberOfValues(image->GetNumberOfPoints());
  other->Fill(5.0f);
  image->GetPointData()->SetScalars(other); // replaces the scalars array
  image->GetPointData()->AddArray(dist);
  vtkNew<vtkSDFLevelSetFilter> levelSet;
  levelSet->SetInputData(image);
  levelSet->SetArrayName("dist");
  levelSet->SetIsoValue(0.2);
  levelSet->Update();
  vtkSmartPointer<vtkSDFNode> node = ReadBack(levelSet->GetOutput());
  ASSERT_TRUE(node);
  double p[3] = { 1.2, 0.0, 0.0 }; // a grid point on the 0.2 level set
  EXPECT_NEAR(node->EvaluateFunction(p), 0.0, 1e-6);
  double q[3] = { 0.0, 0.0, 0.0 };
  EXPECT_NEAR(node->EvaluateFunction(q), -1.2, 1e-6);
}

TEST(SDFLevelSetFilter, GridSurvivesTransformAndCombine)
{
  vtkNew<vtkSDFLevelSetFilter> a;
  a->SetInputData(SphereImage());
  vtkNew<vtkSDFTransformFilter> move;
  move->SetInputConnection(a->GetOutputPort());
  move->SetOperationToTranslate();
  move->SetTranslation(3.0, 0.0, 0.0);
  vtkNew<vtkSDFCombine> both;
  both->AddInputConnection(a->GetOutputPort());
  both->AddInputConnection(move->GetOutputPort());
  both->SetOperationToUnion();
  both->Update();
  vtkFieldData* fd = both->GetOutput()->GetFieldData();
  // Two grids named "SDFGrid0" upstream: the combined data keeps both under two names.
  EXPECT_TRUE(fd->GetArray("SDFGrid0"));
  EXPECT_TRUE(fd->GetArray("SDFGrid1"));
  vtkSmartPointer<vtkSDFNode> node = ReadBack(both->GetOutput());
  ASSERT_TRUE(node);
  double c0[3] = { 0.0, 0.0, 0.0 };
  double c1[3] = { 3.0, 0.0, 0.0 };
  double gap[3] = { 1.5, 0.0, 0.0 };
  EXPECT_NEAR(node->EvaluateFunction(c0), -1.0, 1e-6);
  EXPECT_NEAR(node->EvaluateFunction(c1), -1.0, 1e-6);
  EXPECT_GT(node->EvaluateFunction(gap), 0.3);
}

TEST(SDFLevelSetFilter, BadInputsAreErrors)
{
  struct Case
  {
    vtkSmartPointer<vtkImageData> image;
    std::string message;
  };
  auto noScalars = vtkSmartPointer<vtkImageData>::New();
  noScalars->SetDimensions(4, 4, 4);
  auto flat = SphereImage();
  flat->SetDimensions(N * N, N, 1);
  Case cases[] = { { noScalars, "no point array" }, { SphereImage(3), "1 component" },
    { vtkSmartPointer<vtkImageData>::New(), "empty" }, { flat, "at least 2 points" } };
  for (const Case& c : cases)
  {
    vtkNew<vtkSDFLevelSetFilter> levelSet;
    sdftest::ErrorCatcher errors;
    errors.Watch(levelSet);
    errors.Watch(levelSet->GetExecutive());
    levelSet->SetInputData(c.image);
    levelSet->Update();
    EXPECT_TRUE(errors.Contains(c.message)) << errors.All();
    EXPECT_EQ(levelSet->GetOutput()->GetNumberOfPoints(), 0);
    EXPECT_FALSE(vtkSDFFieldData::HasSDF(levelSet->GetOutput()));
  }
}

TEST(SDFLevelSetFilter, MissingGridArraysAreErrors)
{
  vtkNew<vtkSDFLevelSetFilter> levelSet;
  levelSet->SetInputData(SphereImage());
  levelSet->Update();
  vtkNew<vtkPolyData> copy;
  copy->DeepCopy(levelSet->GetOutput());
  copy->GetFieldData()->RemoveArray("SDFGrid0Geometry");
  std::string error;
  vtkSDFNode* node = vtkSDFFieldData::ReadNode(copy, 0.0, error);
  EXPECT_EQ(node, nullptr);
  EXPECT_NE(error.find("SDFGrid0Geometry"), std::string::npos) << error;
  if (node)
  {
    node->Delete();
  }
}
