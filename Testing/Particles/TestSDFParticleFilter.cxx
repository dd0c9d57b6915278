// vtkSDFParticleFilter as a pipeline object: its output arrays and time steps, stepping
// forward and backward, the emitter, the SDF from a data object, GPU against CPU,
// reproducibility, and clear errors on bad input.
#include "SDFParticleTestUtilities.h"
#include "SDFTestNodes.h"

#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFGrid.h"
#include "vtkSDFSceneIO.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iostream>
#include <limits>

using namespace sdfptest;

namespace
{
Seeds DropSeeds(int n, double r, unsigned int seed = 1u)
{
  Seeds s;
  for (int i = 0; i < n; ++i)
  {
    s.Add(-0.9 + 1.8 * Random01(seed), 0.2 + 1.0 * Random01(seed), -0.9 + 1.8 * Random01(seed),
      -0.5 + Random01(seed), 0.0, -0.5 + Random01(seed), r);
  }
  return s;
}

/** The largest distance between the centres of the same ball in a and b (and its index). */
double LargestDistance(const Balls& a, const Balls& b, size_t* worstBall = nullptr)
{
  double worst = 0.0;
  for (size_t i = 0; i < a.Size(); ++i)
  {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double d = a.P[3 * i + c] - b.P[3 * i + c];
      d2 += d * d;
    }
    if (std::sqrt(d2) > worst)
    {
      worst = std::sqrt(d2);
      if (worstBall)
      {
        *worstBall = i;
      }
    }
  }
  return worst;
}
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, OutputHasPointsVerticesAndArrays)
{
  auto f = MakeFilter(SphereOnFloorScene(), this->GPU());
  f->SetSeedsData(DropSeeds(100, 0.03).ToPolyData());
  ASSERT_TRUE(f->UpdateTimeStep(0.0));
  vtkPolyData* out = f->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), 100);
  EXPECT_EQ(out->GetNumberOfVerts(), 100);
  auto* v = out->GetPointData()->GetArray("Velocity");
  auto* r = out->GetPointData()->GetArray("Radius");
  auto* id = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("Id"));
  ASSERT_TRUE(v && r && id);
  EXPECT_EQ(v->GetNumberOfComponents(), 3);
  EXPECT_EQ(r->GetNumberOfComponents(), 1);
  for (vtkIdType i = 0; i < 100; ++i)
  {
    EXPECT_EQ(id->GetValue(i), i);
    EXPECT_FLOAT_EQ(static_cast<float>(r->GetComponent(i, 0)), 0.03f);
  }
  // The initial state is the seeds themselves.
  Balls b = Read(f);
  Seeds s = DropSeeds(100, 0.03);
  for (size_t i = 0; i < 300; ++i)
  {
    EXPECT_FLOAT_EQ(b.P[i], static_cast<float>(s.P[i]));
    EXPECT_FLOAT_EQ(b.V[i], static_cast<float>(s.V[i]));
  }
}

//------------------------------------------------------------------------------
// Pieces (MPI ranks): each simulates its own run of the balls; together they are the
// whole run, every ball once, with its global Id, on the CPU path bit for bit.
TEST_P(BothPaths, PiecesTogetherAreTheWholeRun)
{
  const int steps = 12;
  auto whole = MakeFilter(SphereOnFloorScene(), this->GPU());
  whole->SetSeedsData(DropSeeds(101, 0.03).ToPolyData());
  Balls all = StepTo(whole, steps);
  ASSERT_EQ(all.Size(), 101u);
  const float tolerance = this->GPU() ? 1e-6f : 0.0f;
  for (int pieces : { 2, 3, 4 })
  {
    std::vector<int> seen(all.Size(), 0);
    for (int piece = 0; piece < pieces; ++piece)
    {
      auto f = MakeFilter(SphereOnFloorScene(), this->GPU());
      f->SetSeedsData(DropSeeds(101, 0.03).ToPolyData());
      ASSERT_TRUE(f->UpdateTimeStep(steps * f->GetTimeStep(), piece, pieces));
      Balls b = Read(f);
      EXPECT_NEAR(static_cast<double>(b.Size()), 101.0 / pieces, 1.0) << piece << "/" << pieces;
      EXPECT_EQ(b.Time, all.Time);
      for (size_t i = 0; i < b.Size(); ++i)
      {
        const auto id = static_cast<size_t>(b.Id[i]);
        ASSERT_LT(id, all.Size());
        ++seen[id];
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_NEAR(b.P[3 * i + c], all.P[3 * id + c], tolerance) << "ball " << id;
          ASSERT_NEAR(b.V[3 * i + c], all.V[3 * id + c], tolerance) << "ball " << id;
        }
        ASSERT_EQ(b.R[i], all.R[id]);
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(all.Size())) << pieces;
  }
  // More pieces than balls: the pieces past the balls are empty, not errors.
  auto few = MakeFilter(SphereOnFloorScene(), this->GPU());
  few->SetSeedsData(DropSeeds(2, 0.03).ToPolyData());
  ASSERT_TRUE(few->UpdateTimeStep(0.0, 0, 4));
  EXPECT_EQ(few->GetOutput()->GetNumberOfPoints(), 0);
  ASSERT_TRUE(few->UpdateTimeStep(0.0, 3, 4));
  EXPECT_EQ(few->GetOutput()->GetNumberOfPoints(), 1);
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, AdvertisesTimeStepsAndStepsForward)
{
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetSeedsData(DropSeeds(64, 0.05).ToPolyData());
  f->SetNumberOfTimeSteps(20);
  f->SetTimeStep(0.02);
  f->UpdateInformation();
  vtkInformation* info = f->GetOutputInformation(0);
  ASSERT_TRUE(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 21);
  const double* t = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  EXPECT_DOUBLE_EQ(t[0], 0.0);
  EXPECT_NEAR(t[20], 0.4, 1e-12);
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  EXPECT_NEAR(range[1], 0.4, 1e-12);

  // Forward requests continue from the last state.
  StepTo(f, 5);
  EXPECT_EQ(f->GetCurrentStep(), 5);
  EXPECT_EQ(f->GetStepsComputed(), 5);
  Balls b10 = StepTo(f, 10);
  EXPECT_EQ(f->GetStepsComputed(), 10);
  EXPECT_NEAR(b10.Time, 0.2, 1e-12);
  // A time between steps rounds to the nearest; beyond the range clamps.
  ASSERT_TRUE(f->UpdateTimeStep(0.2 + 0.004));
  EXPECT_EQ(f->GetCurrentStep(), 10);
  ASSERT_TRUE(f->UpdateTimeStep(100.0));
  EXPECT_EQ(f->GetCurrentStep(), 20);

  // Backward: restarts from a checkpoint (or the start) and gives the same balls.
  f->SetCheckpointInterval(0);
  Balls again = StepTo(f, 10);
  EXPECT_EQ(f->GetCurrentStep(), 10);
  ASSERT_EQ(again.Size(), b10.Size());
  EXPECT_EQ(0, std::memcmp(again.P.data(), b10.P.data(), again.P.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(again.V.data(), b10.V.data(), again.V.size() * sizeof(float)));
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, BackwardRequestUsesCheckpoint)
{
  auto f = MakeFilter(SphereOnFloorScene(), this->GPU());
  f->SetSeedsData(DropSeeds(64, 0.05).ToPolyData());
  f->SetNumberOfTimeSteps(40);
  f->SetCheckpointInterval(10);
  Balls b25 = StepTo(f, 25);
  StepTo(f, 40);
  const int before = f->GetStepsComputed();
  Balls again = StepTo(f, 25);
  // From the checkpoint at step 20: 5 steps, not 25.
  EXPECT_EQ(f->GetStepsComputed() - before, 5);
  EXPECT_EQ(0, std::memcmp(again.P.data(), b25.P.data(), again.P.size() * sizeof(float)));
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, ParameterChangeRestarts)
{
  auto f = MakeFilter(FloorScene(), this->GPU());
  Seeds s;
  s.Add(0.0, 0.05, 0.0, 0.0, 0.0, 0.0, 0.05); // at rest on the floor
  f->SetSeedsData(s.ToPolyData());
  StepTo(f, 10);
  f->SetRestitution(0.1);
  Balls b = StepTo(f, 10);
  EXPECT_EQ(f->GetStepsComputed(), 10); // from step 0 again
  // A new SDF value restarts too.
  auto plane = vtkSDFPlane::SafeDownCast(f->GetSDF());
  plane->SetOffset(-0.5);
  StepTo(f, 10);
  EXPECT_EQ(f->GetStepsComputed(), 10);
  Balls moved = Read(f);
  EXPECT_FLOAT_EQ(b.P[1], 0.05f);
  EXPECT_LT(moved.P[1], b.P[1] - 0.1f); // fell toward the lowered floor
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, EmitterPlacesBallsInRegionOutsideSDF)
{
  auto sdf = SphereOnFloorScene();
  auto f = MakeFilter(sdf, this->GPU());
  f->SetNumberOfParticles(500);
  f->SetEmitterBounds(-0.6, 0.6, 0.05, 1.2, -0.6, 0.6);
  f->SetRadiusRange(0.02, 0.04);
  f->SetRandomSeed(42);
  Balls b = StepTo(f, 0);
  ASSERT_EQ(b.Size(), 500u);
  double rmin = 1, rmax = 0;
  for (size_t i = 0; i < b.Size(); ++i)
  {
    EXPECT_GE(b.P[3 * i], -0.6f);
    EXPECT_LE(b.P[3 * i], 0.6f);
    EXPECT_GE(b.P[3 * i + 1], 0.05f);
    EXPECT_LE(b.P[3 * i + 1], 1.2f);
    rmin = std::min<double>(rmin, b.R[i]);
    rmax = std::max<double>(rmax, b.R[i]);
  }
  EXPECT_GE(rmin, 0.02 - 1e-7);
  EXPECT_LE(rmax, 0.04 + 1e-7);
  EXPECT_GT(rmax - rmin, 0.015);
  EXPECT_GE(MinimumClearance(b, sdf), 0.0) << "emitted balls overlap the SDF";
  // The same seed gives the same balls; the sphere emitter keeps to its ball.
  auto g = MakeFilter(sdf, this->GPU());
  g->SetNumberOfParticles(500);
  g->SetEmitterBounds(-0.6, 0.6, 0.05, 1.2, -0.6, 0.6);
  g->SetRadiusRange(0.02, 0.04);
  g->SetRandomSeed(42);
  Balls c = StepTo(g, 0);
  EXPECT_EQ(0, std::memcmp(b.P.data(), c.P.data(), b.P.size() * sizeof(float)));
  g->SetEmitterShapeToSphere();
  g->SetEmitterCenter(0, 2, 0);
  g->SetEmitterRadius(0.5);
  Balls d = StepTo(g, 0);
  for (size_t i = 0; i < d.Size(); ++i)
  {
    const double dx = d.P[3 * i], dy = d.P[3 * i + 1] - 2.0, dz = d.P[3 * i + 2];
    EXPECT_LE(std::sqrt(dx * dx + dy * dy + dz * dz), 0.5 + 1e-5);
  }
  // Emitted balls are numbered along a Z-order curve: consecutive balls are close, far
  // closer than two random balls of the region (about 0.66 apart on average here).
  double consecutive = 0.0;
  for (size_t i = 1; i < b.Size(); ++i)
  {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d2 += std::pow(b.P[3 * i + c] - b.P[3 * (i - 1) + c], 2.0);
    }
    consecutive += std::sqrt(d2);
  }
  consecutive /= static_cast<double>(b.Size() - 1);
  std::cout << "mean distance between consecutive emitted balls: " << consecutive << "\n";
  EXPECT_LT(consecutive, 0.25);
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, SDFFromFieldData)
{
  // A data object carrying the scene JSON on port 0, as the SDF sources emit it.
  auto carrier = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkStringArray> text;
  text->SetName(vtkSDFFieldData::GetSDFArrayName());
  text->InsertNextValue(vtkSDFSceneIO::WriteNode(FloorScene()));
  carrier->GetFieldData()->AddArray(text);
  auto f = vtkSmartPointer<vtkSDFParticleFilter>::New();
  f->SetUseGPU(this->GPU());
  f->SetSeedsData(DropSeeds(32, 0.05).ToPolyData());
  f->SetSDFData(carrier);
  f->SetNumberOfTimeSteps(120);
  Balls b = StepTo(f, 120);
  ASSERT_EQ(b.Size(), 32u);
  for (size_t i = 0; i < b.Size(); ++i)
  {
    EXPECT_GE(b.P[3 * i + 1], 0.05f * (1.0f - 1e-4f)); // on the floor, not through it
  }
}

//------------------------------------------------------------------------------
// GPU and CPU agree within 0.01 r after 50 steps: balls falling onto a sphere on the floor,
// bouncing off it and rolling into the crevice around it. (The two compilers round sdfMap
// differently by an ulp here and there, and bounces off curved surfaces amplify that; the
// seeds start clear of the SDF, since pushing a ball out from deep inside a sphere
// amplifies it most.)
TEST_F(GPUOnly, GPUAgreesWithCPU)
{
  auto sdf = SphereOnFloorScene();
  const double r = 0.03;
  Seeds s = DropSeeds(1024, r, 9u);
  s.RemoveOverlaps(sdf);
  const size_t n = s.Size();
  Balls out[2];
  for (int gpu = 0; gpu < 2; ++gpu)
  {
    auto f = MakeFilter(sdf, gpu == 1);
    f->SetSeedsData(s.ToPolyData());
    f->SetRestitution(0.5);
    f->SetFriction(0.3);
    out[gpu] = StepTo(f, 50);
    ASSERT_EQ(out[gpu].Size(), n);
  }
  size_t worstBall = 0;
  const double worst = LargestDistance(out[0], out[1], &worstBall);
  std::cout << "largest GPU/CPU difference after 50 steps: " << worst / r << " radii (ball "
            << worstBall << ")\n";
  EXPECT_LE(worst, 0.01 * r);
}

//------------------------------------------------------------------------------
TEST_F(GPUOnly, TwoRunsAreBitwiseIdentical)
{
  auto sdf = RoomScene(1.0);
  Seeds s = DropSeeds(4096, 0.02, 4u);
  Balls out[2];
  for (int run = 0; run < 2; ++run)
  {
    auto f = MakeFilter(sdf, true);
    f->SetSeedsData(s.ToPolyData());
    out[run] = StepTo(f, 60);
    ASSERT_EQ(out[run].Size(), 4096u);
  }
  EXPECT_EQ(0, std::memcmp(out[0].P.data(), out[1].P.data(), out[0].P.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(out[0].V.data(), out[1].V.data(), out[0].V.size() * sizeof(float)));
}

//------------------------------------------------------------------------------
TEST_F(GPUOnly, RendersIntoAGivenWindow)
{
  // The filter shares a window (one context for simulation and drawing).
  vtkSmartPointer<vtkRenderWindow> win;
  auto f = MakeFilter(FloorScene(), true);
  f->SetSeedsData(DropSeeds(64, 0.05).ToPolyData());
  Balls own = StepTo(f, 30);
  auto g = MakeFilter(FloorScene(), true);
  g->SetRenderWindow(f->GetRenderWindow());
  g->SetSeedsData(DropSeeds(64, 0.05).ToPolyData());
  Balls shared = StepTo(g, 30);
  EXPECT_EQ(g->GetRenderWindow(), f->GetRenderWindow());
  EXPECT_EQ(0, std::memcmp(own.P.data(), shared.P.data(), own.P.size() * sizeof(float)));
}

//------------------------------------------------------------------------------
TEST_F(GPUOnly, ReleaseGraphicsResourcesKeepsTheState)
{
  auto sdf = SphereOnFloorScene();
  Seeds s = DropSeeds(256, 0.03, 2u);
  s.RemoveOverlaps(sdf);
  auto f = MakeFilter(sdf, true);
  f->SetSeedsData(s.ToPolyData());
  f->SetCheckpointInterval(0);
  Balls straight = StepTo(f, 40);
  auto g = MakeFilter(sdf, true);
  g->SetSeedsData(s.ToPolyData());
  g->SetCheckpointInterval(0);
  StepTo(g, 25);
  g->ReleaseGraphicsResources(); // e.g. the window goes away
  const int before = g->GetStepsComputed();
  Balls resumed = StepTo(g, 40);
  EXPECT_EQ(g->GetStepsComputed() - before, 15); // continued from step 25
  EXPECT_EQ(0, std::memcmp(straight.P.data(), resumed.P.data(), straight.P.size() * sizeof(float)));
}

//------------------------------------------------------------------------------
// Bad input: a clear error from the filter, no output, no crash.
namespace
{
void ExpectError(vtkSDFParticleFilter* f, const std::string& words)
{
  ErrorCatcher errors(f);
  EXPECT_FALSE(f->UpdateTimeStep(0.0));
  EXPECT_TRUE(errors.Contains(words)) << "expected an error with \"" << words << "\"; got:\n"
                                      << errors.All();
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 0);
}
}

TEST_P(BothPaths, ZeroBallsIsAnError)
{
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetNumberOfParticles(0);
  ExpectError(f, "No balls");
  // An empty seed input with no emitter count either.
  f->SetSeedsData(vtkSmartPointer<vtkPolyData>::New());
  ExpectError(f, "No balls");
}

TEST_P(BothPaths, NaNPositionIsAnError)
{
  Seeds s = DropSeeds(10, 0.05);
  s.P[3 * 7 + 1] = std::numeric_limits<double>::quiet_NaN();
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetSeedsData(s.ToPolyData());
  ExpectError(f, "Seed point 7 has a non-finite position");
  s = DropSeeds(10, 0.05);
  s.V[3 * 2] = std::numeric_limits<double>::infinity();
  f->SetSeedsData(s.ToPolyData());
  ExpectError(f, "Seed point 2 has a non-finite velocity");
}

TEST_P(BothPaths, NonPositiveRadiusIsAnError)
{
  Seeds s = DropSeeds(10, 0.05);
  s.R[4] = 0.0;
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetSeedsData(s.ToPolyData());
  ExpectError(f, "Seed point 4 has radius 0");
  s.R[4] = -1.0;
  f->SetSeedsData(s.ToPolyData());
  ExpectError(f, "Seed point 4 has radius -1");
  auto g = MakeFilter(FloorScene(), this->GPU());
  g->SetRadiusRange(0.0, 0.1);
  ExpectError(g, "RadiusRange");
}

TEST_P(BothPaths, NonPositiveTimeStepIsAnError)
{
  for (double dt : { 0.0, -0.01, std::numeric_limits<double>::quiet_NaN() })
  {
    auto f = MakeFilter(FloorScene(), this->GPU());
    f->SetSeedsData(DropSeeds(10, 0.05).ToPolyData());
    f->SetTimeStep(dt);
    ExpectError(f, "TimeStep must be a positive number");
  }
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetSeedsData(DropSeeds(10, 0.05).ToPolyData());
  f->SetSubSteps(0);
  ExpectError(f, "SubSteps must be >= 1");
  f->SetSubSteps(1);
  f->SetRestitution(1.5);
  ExpectError(f, "Restitution must be in [0, 1]");
}

TEST_P(BothPaths, MissingSDFIsAnError)
{
  auto f = MakeFilter(nullptr, this->GPU());
  f->SetSeedsData(DropSeeds(10, 0.05).ToPolyData());
  ExpectError(f, "No SDF");
}

TEST_P(BothPaths, SetSDFTakesPrecedenceOverPortZero)
{
  // Port 0 carries text that is no node tree: SetSDF()'s tree is used and port 0 never
  // read; without SetSDF() the filter names the bad input.
  auto carrier = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkStringArray> text;
  text->SetName(vtkSDFFieldData::GetSDFArrayName());
  text->InsertNextValue("{ not a tree");
  carrier->GetFieldData()->AddArray(text);
  auto f = MakeFilter(FloorScene(), this->GPU());
  f->SetSDFData(carrier);
  f->SetSeedsData(DropSeeds(10, 0.05).ToPolyData());
  f->SetNumberOfTimeSteps(5);
  EXPECT_EQ(StepTo(f, 5).Size(), 10u);
  f->SetSDF(nullptr);
  ExpectError(f, "The SDF input (port 0): the input's SDF is not a valid node tree");
}

TEST_F(GPUOnly, MoreBallsThanTexturesHoldIsAnError)
{
  auto f = MakeFilter(FloorScene(), true);
  f->SetMaximumTextureSize(8); // 64 balls
  f->SetSeedsData(DropSeeds(65, 0.05).ToPolyData());
  ExpectError(f, "65 balls do not fit the particle textures: at most 8 x 8 = 64 balls");
  // 64 fit, and the filter recovers.
  f->SetSeedsData(DropSeeds(64, 0.05).ToPolyData());
  EXPECT_TRUE(f->UpdateTimeStep(0.1));
  EXPECT_EQ(f->GetOutput()->GetNumberOfPoints(), 64);
}

//------------------------------------------------------------------------------
// 256 balls of radius r = 0.03 dropped on `scene` (seeded) agree within r / 4 on the GPU
// and the CPU after 40 steps, and none ends inside the GPU's surface.
void ExpectGPUAsCPU(vtkSDFNode* scene, unsigned seed, const char* what)
{
  const double r = 0.03;
  Seeds s = DropSeeds(256, r, seed);
  s.RemoveOverlaps(scene);
  Balls out[2];
  for (int gpu = 0; gpu < 2; ++gpu)
  {
    auto f = MakeFilter(scene, gpu == 1);
    f->SetSeedsData(s.ToPolyData());
    out[gpu] = StepTo(f, 40);
    ASSERT_EQ(out[gpu].Size(), s.Size());
  }
  const double worst = LargestDistance(out[0], out[1]);
  std::cout << "largest GPU/CPU difference after 40 steps on " << what << ": " << worst / r
            << " radii\n";
  EXPECT_LE(worst, 0.25 * r);
  EXPECT_GT(MinimumClearance(out[1], scene), -0.05);
}

// A grid scene (vtkSDFGrid: on the GPU a 3D texture): the sphere on the floor sampled
// every 0.05. The GPU balls collide with what the texture holds: they agree with the CPU
// reference, which interpolates the same samples, and none ends inside the grid's surface.
TEST_F(GPUOnly, GridScenesCollideAsOnTheCPU)
{
  auto exact = SphereOnFloorScene();
  vtkNew<vtkImageData> image;
  image->SetDimensions(49, 37, 49);
  image->SetOrigin(-1.2, -0.4, -1.2);
  image->SetSpacing(0.05, 0.05, 0.05);
  vtkNew<vtkFloatArray> values;
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    values->SetValue(id, static_cast<float>(exact->FunctionValue(x)));
  }
  image->GetPointData()->SetScalars(values);
  auto grid = vtkSmartPointer<vtkSDFGrid>::New();
  grid->SetImage(image);
  ExpectGPUAsCPU(grid, 9u, "the grid"); // measured: 0.07 r (llvmpipe)
}

//------------------------------------------------------------------------------
// A union of the floor and 49 bumps (a data-driven run of spheres: on the GPU a BVH in a
// data texture): the GPU balls collide with the bumps as the CPU reference does.
TEST_F(GPUOnly, DataDrivenUnionsCollideAsOnTheCPU)
{
  auto bumps = sdftest::With<vtkSDFBoolean>({ FloorScene() });
  for (int i = 0; i < 49; ++i)
  {
    bumps->AddChild(
      sdftest::Sphere(glm::dvec3(-0.9 + 0.3 * (i % 7), 0.0, -0.9 + 0.3 * (i / 7)), 0.12));
  }
  ASSERT_EQ(bumps->GetNumberOfDataDrivenChildren(), 49);
  ExpectGPUAsCPU(bumps, 5u, "the bumps");
}

INSTANTIATE_TEST_SUITE_P(Particles, BothPaths, ::testing::Values(false, true), PathName);
