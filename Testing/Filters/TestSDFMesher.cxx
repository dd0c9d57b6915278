// Unit tests of vtkSDFMesher and vtkSDFMeshAccuracy: closed, accurate meshes of smooth
// primitives, the sparse path gives the dense path's surface, pieces partition it, the
// triangles face outwards, and bad settings are errors.
#include "SDFFiltersTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkClipPolyData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFlyingEdges3D.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFMeshAccuracy.h"
#include "vtkSDFMesher.h"
#include "vtkSDFSampler.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

using sdftest::ErrorCatcher;

namespace
{
vtkSmartPointer<vtkSDFMeshAccuracy> Measure(vtkPolyData* mesh, vtkSDFNode* sdf, double iso = 0.0)
{
  auto acc = vtkSmartPointer<vtkSDFMeshAccuracy>::New();
  acc->SetInputData(mesh);
  acc->SetSDF(sdf);
  acc->SetIsoValue(iso);
  acc->Update();
  return acc;
}

double Field(vtkPolyData* pd, const char* name)
{
  vtkDataArray* a = pd->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

// Same triangles, same point positions (within tol) in both meshes.
void ExpectSameSurface(vtkPolyData* a, vtkPolyData* b, double tol)
{
  ASSERT_EQ(a->GetNumberOfPolys(), b->GetNumberOfPolys());
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(b);
  locator->BuildLocator();
  double worst = 0.0;
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double x[3], y[3];
    a->GetPoint(i, x);
    b->GetPoint(locator->FindClosestPoint(x), y);
    worst = std::max(worst, std::sqrt(vtkMath::Distance2BetweenPoints(x, y)));
  }
  EXPECT_LE(worst, tol);
}
}

// Marching cubes places a vertex where the linear interpolant of the two end values of a
// grid edge vanishes. For an exact SDF f with |d2f/ds2| <= k along the edge (k = the
// largest curvature of the level sets near the surface), the interpolation error at the
// vertex is |f(v)| <= k t (1 - t) h^2 / 2 <= k h^2 / 8, i.e. k h / 8 voxels. Float
// rounding of the vertex and of the evaluation adds ~1e-7 absolute here. The thresholds
// below are this bound, and the grids are chosen so that it is below the issue's
// 0.01 voxel.
TEST(SDFMesher, SphereIsClosedAndAccurate)
{
  const double R = 1.0;
  auto sdf = sdftest::Sphere(0.03, -0.05, 0.07, R);
  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(sdf);
  mesher->SetModelBounds(-1.3, 1.3, -1.3, 1.3, -1.3, 1.3);
  mesher->SetSampleDimensions(81, 81, 81);
  mesher->ComputeNormalsOff(); // the mesh's own normals, from vtkPolyDataNormals
  mesher->Update();
  vtkPolyData* mesh = mesher->GetOutput();
  ASSERT_GT(mesh->GetNumberOfPolys(), 10000);
  const double h = 2.6 / 80;
  const double kappa = 1.0 / (R - std::sqrt(3.0) * h); // level sets within a cell of the surface
  const double bound = kappa * h * h / 8.0 + 1e-6;
  ASSERT_LT(bound / h, 0.01);

  auto acc = Measure(mesh, sdf);
  std::cout << "sphere: max |sdf| " << acc->GetMaxDistanceError() / h << " voxel (bound "
            << bound / h << "), normals max " << acc->GetMaxNormalError() << " deg, RMS "
            << acc->GetRMSNormalError() << " deg\n";
  EXPECT_LE(acc->GetMaxDistanceError(), bound) << "in voxels: " << acc->GetMaxDistanceError() / h;
  EXPECT_LT(acc->GetMaxDistanceError() / h, 0.01);
  EXPECT_LT(acc->GetRMSDistanceError(), acc->GetMaxDistanceError());
  EXPECT_EQ(acc->GetBoundaryEdges(), 0);
  EXPECT_EQ(acc->GetNonManifoldEdges(), 0);
  EXPECT_FALSE(acc->GetNormalsFlipped()) << "the mesher's triangles face outwards";
  // Polygon-averaged normals of a 30-voxel sphere: deviations of a few degrees, most at
  // the slivers marching cubes makes where the surface passes close to a grid point.
  EXPECT_LT(acc->GetRMSNormalError(), 2.0);
  EXPECT_LT(acc->GetMaxNormalError(), 15.0);

  vtkPolyData* out = acc->GetOutput();
  EXPECT_NE(out->GetPointData()->GetArray("DistanceError"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("NormalError"), nullptr);
  EXPECT_DOUBLE_EQ(Field(out, "MaxDistanceError"), acc->GetMaxDistanceError());
  EXPECT_DOUBLE_EQ(Field(out, "BoundaryEdges"), 0.0);
  EXPECT_DOUBLE_EQ(Field(out, "NonManifoldEdges"), 0.0);
  EXPECT_FALSE(std::isnan(Field(out, "RMSDistanceError")));
  EXPECT_FALSE(std::isnan(Field(out, "MaxNormalError")));

  // With the SDF's normals the angle error is that of the gradient estimate only.
  mesher->ComputeNormalsOn();
  mesher->Update();
  auto withNormals = Measure(mesher->GetOutput(), sdf);
  EXPECT_LT(withNormals->GetMaxNormalError(), 0.1);
}

TEST(SDFMesher, TorusIsClosedAndAccurate)
{
  const double R = 1.0, r = 0.5, h = 0.025;
  auto sdf = sdftest::Torus(0.01, 0.02, -0.03, R, r);
  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(sdf);
  mesher->SetSpacing(h); // bounds: the torus's, padded
  mesher->Update();
  vtkPolyData* mesh = mesher->GetOutput();
  ASSERT_GT(mesh->GetNumberOfPolys(), 10000);
  // Level-set curvatures of a torus: 1 / (distance to the core circle) across the tube
  // and cos(theta) / (distance to the axis) around it.
  const double kappa = std::max(1.0 / (r - std::sqrt(3.0) * h), 1.0 / (R - r - std::sqrt(3.0) * h));
  const double bound = kappa * h * h / 8.0 + 1e-6;
  ASSERT_LT(bound / h, 0.01);
  auto acc = Measure(mesh, sdf);
  std::cout << "torus: max |sdf| " << acc->GetMaxDistanceError() / h << " voxel (bound "
            << bound / h << ")\n";
  EXPECT_LE(acc->GetMaxDistanceError(), bound) << "in voxels: " << acc->GetMaxDistanceError() / h;
  EXPECT_LT(acc->GetMaxDistanceError() / h, 0.01);
  EXPECT_EQ(acc->GetBoundaryEdges(), 0);
  EXPECT_EQ(acc->GetNonManifoldEdges(), 0);
  EXPECT_FALSE(acc->GetNormalsFlipped());
  EXPECT_LT(acc->GetMaxNormalError(), 0.1);
}

TEST(SDFMesher, SparseEqualsDense)
{
  auto sdf = sdftest::DefaultSDF();
  struct Case
  {
    int Dims[3];
    int Block;
    int Brick;
    double Iso;
  };
  // Default layout, blocks as large as bricks, a brick size rounded up to a multiple of
  // the block size (10 -> 12), and tiny blocks.
  for (const Case& c : { Case{ { 64, 64, 64 }, 4, 32, 0.0 }, Case{ { 61, 77, 45 }, 8, 8, 0.35 },
         Case{ { 50, 50, 50 }, 4, 10, -0.2 }, Case{ { 40, 52, 36 }, 2, 16, 0.1 } })
  {
    SCOPED_TRACE(c.Dims[0]);
    vtkNew<vtkSDFMesher> dense;
    dense->SetSDF(sdf);
    dense->SetSampleDimensions(const_cast<int*>(c.Dims));
    dense->SetIsoValue(c.Iso);
    dense->SparseOff();
    dense->Update();
    vtkNew<vtkSDFMesher> sparse;
    sparse->SetSDF(sdf);
    sparse->SetSampleDimensions(const_cast<int*>(c.Dims));
    sparse->SetIsoValue(c.Iso);
    sparse->SetBlockSize(c.Block);
    sparse->SetBrickSize(c.Brick);
    sparse->SparseOn();
    sparse->Update();
    EXPECT_LT(sparse->GetNumberOfBandBlocks(), sparse->GetNumberOfBlocks());
    if (c.Brick == 32)
    {
      // (Tiny bricks on coarse grids evaluate their shared faces twice: no saving there.)
      EXPECT_LT(sparse->GetNumberOfEvaluations(), dense->GetNumberOfEvaluations() / 2);
    }
    ASSERT_GT(dense->GetOutput()->GetNumberOfPolys(), 1000);
    ExpectSameSurface(sparse->GetOutput(), dense->GetOutput(), 1e-6);

    // Without merging the triangles are the same; only seam points are doubled.
    vtkNew<vtkSDFMesher> raw;
    raw->SetSDF(sdf);
    raw->SetSampleDimensions(const_cast<int*>(c.Dims));
    raw->SetIsoValue(c.Iso);
    raw->SetBlockSize(c.Block);
    raw->SetBrickSize(c.Brick);
    raw->MergePointsOff();
    raw->Update();
    EXPECT_EQ(raw->GetOutput()->GetNumberOfPolys(), dense->GetOutput()->GetNumberOfPolys());
    EXPECT_GT(raw->GetOutput()->GetNumberOfPoints(), dense->GetOutput()->GetNumberOfPoints());

    auto acc = Measure(sparse->GetOutput(), sdf, c.Iso);
    EXPECT_EQ(acc->GetBoundaryEdges(), 0);
  }
}

TEST(SDFMesher, DenseEqualsSamplerAndFlyingEdges)
{
  // The dense path is vtkSDFSampler + vtkFlyingEdges3D; only the winding is reversed.
  auto sdf = sdftest::DefaultSDF();
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetSampleDimensions(40, 60, 30);
  vtkNew<vtkFlyingEdges3D> fe;
  fe->SetInputConnection(sampler->GetOutputPort());
  fe->SetValue(0, 0.0);
  fe->Update();
  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(sdf);
  mesher->SetSampleDimensions(40, 60, 30);
  mesher->SparseOff();
  mesher->Update();
  ExpectSameSurface(mesher->GetOutput(), fe->GetOutput(), 1e-6);
}

TEST(SDFMesher, PiecesPartitionTheSurface)
{
  auto sdf = sdftest::DefaultSDF();
  for (bool sparse : { true, false })
  {
    vtkNew<vtkSDFMesher> whole;
    whole->SetSDF(sdf);
    whole->SetSampleDimensions(48, 64, 40);
    whole->SetSparse(sparse);
    whole->Update();
    vtkNew<vtkAppendPolyData> append;
    int nonEmpty = 0;
    for (int piece = 0; piece < 3; ++piece)
    {
      vtkNew<vtkSDFMesher> part;
      part->SetSDF(sdf);
      part->SetSampleDimensions(48, 64, 40);
      part->SetSparse(sparse);
      part->UpdatePiece(piece, 3, 0);
      nonEmpty += part->GetOutput()->GetNumberOfPolys() > 0 ? 1 : 0;
      vtkNew<vtkPolyData> copy;
      copy->DeepCopy(part->GetOutput());
      append->AddInputData(copy);
    }
    append->Update();
    EXPECT_GE(nonEmpty, 2);
    EXPECT_EQ(append->GetOutput()->GetNumberOfPolys(), whole->GetOutput()->GetNumberOfPolys());
  }
}

TEST(SDFMesher, TrianglesFaceOutwards)
{
  auto sdf = sdftest::Torus(0, 0, 0, 1.0, 0.3);
  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(sdf);
  mesher->SetSampleDimensions(40, 40, 40);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputConnection(mesher->GetOutputPort());
  normals->ComputeCellNormalsOn();
  normals->ComputePointNormalsOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->SplittingOff();
  normals->Update();
  vtkPolyData* pd = normals->GetOutput();
  vtkDataArray* cn = pd->GetCellData()->GetNormals();
  ASSERT_NE(cn, nullptr);
  vtkIdType outward = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    double x[3], n[3], g[3];
    pd->GetPoint(pd->GetCell(c)->GetPointId(0), x);
    cn->GetTuple(c, n);
    sdf->EvaluateGradient(x, g);
    outward += vtkMath::Dot(n, g) > 0 ? 1 : 0;
  }
  EXPECT_EQ(outward, pd->GetNumberOfCells());
}

TEST(SDFMeshAccuracy, DetectsOpenAndNonManifoldMeshesAndInwardNormals)
{
  auto sdf = sdftest::Sphere(0, 0, 0, 1.0);
  // An inward mesh (vtkFlyingEdges3D's own winding).
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetSampleDimensions(30, 30, 30);
  vtkNew<vtkFlyingEdges3D> fe;
  fe->SetInputConnection(sampler->GetOutputPort());
  fe->SetValue(0, 0.0);
  fe->ComputeNormalsOff();
  fe->Update();
  auto inward = Measure(fe->GetOutput(), sdf);
  EXPECT_TRUE(inward->GetNormalsFlipped());
  EXPECT_LT(inward->GetRMSNormalError(), 5.0);
  EXPECT_EQ(inward->GetBoundaryEdges(), 0);

  // Half of it: open along a circle.
  vtkNew<vtkPlane> plane;
  plane->SetNormal(0, 0, 1);
  plane->SetOrigin(0, 0, 0.013);
  vtkNew<vtkClipPolyData> clip;
  clip->SetInputConnection(fe->GetOutputPort());
  clip->SetClipFunction(plane);
  clip->Update();
  auto open = Measure(clip->GetOutput(), sdf);
  EXPECT_GT(open->GetBoundaryEdges(), 20);
  EXPECT_EQ(open->GetNonManifoldEdges(), 0);

  // Three triangles on one edge.
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 1);
  pts->InsertNextPoint(0, 1, 0);
  pts->InsertNextPoint(1, 0, 0);
  pts->InsertNextPoint(-1, 0, 0);
  pts->InsertNextPoint(0, 0, -1);
  vtkNew<vtkCellArray> tris;
  const vtkIdType t[3][3] = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 1, 4 } };
  for (const auto& tri : t)
  {
    tris->InsertNextCell(3, tri);
  }
  vtkNew<vtkPolyData> fan;
  fan->SetPoints(pts);
  fan->SetPolys(tris);
  auto fanAcc = Measure(fan, sdf);
  EXPECT_EQ(fanAcc->GetNonManifoldEdges(), 1);
  EXPECT_EQ(fanAcc->GetBoundaryEdges(), 6);
  // Vertices on the unit sphere: no distance error.
  EXPECT_LT(fanAcc->GetMaxDistanceError(), 1e-6);
}

TEST(SDFMesher, BadInputsAreErrors)
{
  ErrorCatcher errors;
  vtkNew<vtkSDFMesher> mesher;
  errors.Watch(mesher);
  errors.Watch(mesher->GetExecutive());
  auto expectError = [&](const char* text) { sdftest::ExpectUpdateError(mesher, errors, text); };
  expectError("no SDF");
  auto sdf = sdftest::Sphere(0, 0, 0, 1);
  mesher->SetSDF(sdf);
  mesher->SetSampleDimensions(10, -1, 10);
  expectError("sample dimensions must be positive");
  mesher->SetSampleDimensions(10, 10, 10);
  mesher->SetModelBounds(0, 0, 0, 0, 0, 0);
  expectError("model bounds are empty");
  mesher->UseSDFBoundsOn();
  mesher->SetSpacing(std::numeric_limits<double>::quiet_NaN());
  expectError("spacing must be three positive numbers");
  mesher->SetSpacing(0, 0, 0);
  mesher->SetIsoValue(std::numeric_limits<double>::infinity());
  expectError("iso-value");
  mesher->SetIsoValue(0);
  mesher->SparseOff();
  mesher->SetSampleDimensions(100000, 100000, 100000);
  expectError("available physical memory");
  // Sparse, the list of 3e10 bricks alone is too much; and a surface whose pieces pass
  // the memory limit stops the contouring with an error, not std::bad_alloc.
  mesher->SparseOn();
  expectError("the list of its 3.05176e+10 bricks");
  mesher->SetSampleDimensions(200, 200, 200);
  mesher->SetMemoryLimit(1.0);
  expectError("the surface needs more than");
  mesher->SetMemoryLimit(0.0);
  mesher->SparseOff();
  // Bounds whose extent overflows a double say so (not "too many points").
  mesher->UseSDFBoundsOff();
  mesher->SetModelBounds(-1e308, 1e308, -1, 1, -1, 1);
  expectError("too large to sample along x");
  mesher->UseSDFBoundsOn();
  // The sparse path needs no grid: a huge grid of a small sphere is refused only when
  // dense, but a flat grid has no cells and gives an empty mesh without error.
  mesher->SetSampleDimensions(10, 10, 1);
  errors.Clear();
  mesher->Update();
  EXPECT_TRUE(errors.Messages.empty()) << errors.All();
  EXPECT_EQ(mesher->GetOutput()->GetNumberOfCells(), 0);

  ErrorCatcher accErrors;
  vtkNew<vtkSDFMeshAccuracy> acc;
  accErrors.Watch(acc);
  accErrors.Watch(acc->GetExecutive());
  vtkNew<vtkPolyData> empty;
  acc->SetInputData(empty);
  acc->Update();
  EXPECT_TRUE(accErrors.Contains("no SDF")) << accErrors.All();
}

TEST(SDFMesher, PrintSelf)
{
  vtkNew<vtkSDFMesher> mesher;
  vtkNew<vtkSDFMeshAccuracy> acc;
  std::ostringstream os;
  mesher->Print(os);
  acc->Print(os);
  EXPECT_NE(os.str().find("Sparse"), std::string::npos);
  EXPECT_NE(os.str().find("BoundaryEdges"), std::string::npos);
}

TEST(SDFMesher, SDFFromTheInput)
{
  // The tree carried as pipeline data (vtkSDFFieldData) meshes like SetSDF()'s.
  auto sdf = sdftest::DefaultSDF();
  vtkNew<vtkPolyData> proxy;
  std::string error;
  ASSERT_TRUE(vtkSDFFieldData::MakeProxy(sdf, 0.4, nullptr, 0, 1, proxy, error)) << error;
  vtkNew<vtkSDFMesher> fromInput;
  fromInput->SetInputData(proxy);
  fromInput->SetSampleDimensions(40, 50, 30);
  fromInput->Update();
  vtkNew<vtkSDFMesher> direct;
  direct->SetSDF(sdf);
  direct->SetSampleDimensions(40, 50, 30);
  direct->Update();
  ASSERT_GT(direct->GetOutput()->GetNumberOfPolys(), 1000);
  ExpectSameSurface(fromInput->GetOutput(), direct->GetOutput(), 1e-6);

  // An input without an SDF is an error.
  ErrorCatcher errors;
  errors.Watch(fromInput);
  errors.Watch(fromInput->GetExecutive());
  vtkNew<vtkPolyData> plain;
  fromInput->SetInputData(plain);
  fromInput->Update();
  EXPECT_TRUE(errors.Contains("carries no SDF")) << errors.All();
  EXPECT_EQ(fromInput->GetOutput()->GetNumberOfCells(), 0);
}

TEST(SDFMesher, InputSDFFollowsTheRequestedTimeAndReachesTheAccuracy)
{
  // The input's SDF (stored at 0.4) is meshed at the requested time 1.0; the mesh carries
  // the SDF on, so vtkSDFMeshAccuracy measures it against its own SDF, against the SDF
  // on port 1, or against SetSDF()'s tree, with the same numbers.
  sdftest::InputAndDirect<vtkSDFMesher> both(40, 50, 30);
  ASSERT_TRUE(both.Updated);
  vtkPolyData* proxy = both.Proxy;
  vtkSDFMesher* fromInput = both.FromInput;
  vtkSDFMesher* direct = both.Direct;
  vtkPolyData* mesh = fromInput->GetOutput();
  ExpectSameSurface(mesh, direct->GetOutput(), 1e-6);
  EXPECT_EQ(vtkSDFFieldData::GetSDFText(mesh), vtkSDFFieldData::GetSDFText(proxy));
  ASSERT_TRUE(mesh->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()));
  EXPECT_EQ(mesh->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0);
  fromInput->UpdatePiece(1, 2, 0);
  EXPECT_EQ(fromInput->GetInputInformation(0, 0)->Get(
              vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()),
    1);

  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(direct->GetOutput());
  auto measure = [&](vtkSDFMeshAccuracy* acc)
  {
    acc->SetInputData(copy);
    EXPECT_TRUE(acc->UpdateTimeStep(1.0));
    return acc->GetMaxDistanceError();
  };
  vtkNew<vtkSDFMeshAccuracy> own;
  copy->GetFieldData()->ShallowCopy(mesh->GetFieldData());
  const double e0 = measure(own);
  vtkNew<vtkSDFMeshAccuracy> port1;
  port1->SetSDFData(proxy);
  const double e1 = measure(port1);
  vtkNew<vtkSDFMeshAccuracy> node;
  node->SetSDF(sdftest::DefaultSDF(1.0));
  const double e2 = measure(node);
  EXPECT_GT(e2, 0.0);
  EXPECT_EQ(e0, e2);
  EXPECT_EQ(e1, e2);
  // Without a requested time the stored one (0.4) is used: the errors grow.
  vtkNew<vtkSDFMeshAccuracy> stale;
  stale->SetSDFData(proxy);
  stale->SetInputData(copy);
  stale->Update();
  EXPECT_GT(stale->GetMaxDistanceError(), e2 + 1e-3) << e2;
}
