// Unit tests of vtkSDFSampler: values equal direct evaluation (and vtkSampleFunction's),
// the narrow band equals the dense grid clamped to the band, sub-extents and streaming
// equal the whole, and every bad setting is an error, never a crash.
#include "SDFFiltersTestUtilities.h"

#include "vtkExecutive.h"
#include "vtkExtentTranslator.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageDataStreamer.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFPlane.h"
#include "vtkSDFSampler.h"
#include "vtkSampleFunction.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using sdftest::ErrorCatcher;

namespace
{
vtkFloatArray* Distance(vtkImageData* image)
{
  return vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Distance"));
}

vtkSmartPointer<vtkSDFSampler> MakeSampler(vtkSDFNode* sdf, int nx, int ny, int nz)
{
  auto s = vtkSmartPointer<vtkSDFSampler>::New();
  s->SetSDF(sdf);
  s->SetModelBounds(-7.0, 6.5, -12.0, 11.0, -6.0, 7.0);
  s->SetSampleDimensions(nx, ny, nz);
  return s;
}
}

TEST(SDFSampler, EqualsDirectEvaluation)
{
  auto sdf = sdftest::DefaultSDF();
  auto sampler = MakeSampler(sdf, 23, 31, 17);
  sampler->Update();
  vtkImageData* image = sampler->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], 23);
  ASSERT_EQ(dims[1], 31);
  ASSERT_EQ(dims[2], 17);
  double origin[3], spacing[3];
  image->GetOrigin(origin);
  image->GetSpacing(spacing);
  EXPECT_DOUBLE_EQ(origin[0], -7.0);
  EXPECT_DOUBLE_EQ(origin[1] + 30 * spacing[1], 11.0);
  vtkFloatArray* d = Distance(image);
  ASSERT_NE(d, nullptr);
  ASSERT_EQ(d, image->GetPointData()->GetScalars());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    // The float Evaluate at the float point: the same computation, bit for bit.
    const glm::vec3 p(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
    ASSERT_EQ(d->GetValue(id), sdf->Evaluate(p)) << "point " << id;
    // The vtkImplicitFunction interface agrees within float rounding.
    ASSERT_NEAR(
      d->GetValue(id), sdf->EvaluateFunction(x), 1e-5 * (1.0 + std::abs(d->GetValue(id))));
  }
}

TEST(SDFSampler, MatchesVTKSampleFunction)
{
  auto sdf = sdftest::DefaultSDF();
  auto sampler = MakeSampler(sdf, 20, 24, 18);
  sampler->Update();
  vtkNew<vtkSampleFunction> reference;
  reference->SetImplicitFunction(sdf);
  reference->SetModelBounds(-7.0, 6.5, -12.0, 11.0, -6.0, 7.0);
  reference->SetSampleDimensions(20, 24, 18);
  reference->SetOutputScalarTypeToFloat();
  reference->ComputeNormalsOff();
  reference->Update();
  vtkDataArray* ref = reference->GetOutput()->GetPointData()->GetScalars();
  vtkFloatArray* d = Distance(sampler->GetOutput());
  ASSERT_EQ(ref->GetNumberOfTuples(), d->GetNumberOfTuples());
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
  {
    ASSERT_NEAR(d->GetValue(i), ref->GetTuple1(i), 1e-5 * (1.0 + std::abs(d->GetValue(i))));
  }
}

TEST(SDFSampler, GradientOfASphere)
{
  auto sdf = sdftest::Sphere(0.1, -0.2, 0.05, 0.8);
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetModelBounds(-1, 1, -1, 1, -1, 1);
  sampler->SetSampleDimensions(15, 16, 17);
  sampler->ComputeGradientsOn();
  sampler->Update();
  vtkImageData* image = sampler->GetOutput();
  vtkDataArray* g = image->GetPointData()->GetArray("Gradient");
  ASSERT_NE(g, nullptr);
  ASSERT_EQ(g->GetNumberOfComponents(), 3);
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3], v[3];
    image->GetPoint(id, x);
    g->GetTuple(id, v);
    const double r = std::sqrt(
      (x[0] - 0.1) * (x[0] - 0.1) + (x[1] + 0.2) * (x[1] + 0.2) + (x[2] - 0.05) * (x[2] - 0.05));
    if (r < 0.2)
    {
      continue; // near the centre, where the gradient is undefined
    }
    // Central differences with a tenth-voxel step: error ~ step^2 / r^2 plus rounding.
    EXPECT_NEAR(v[0], (x[0] - 0.1) / r, 2e-3);
    EXPECT_NEAR(v[1], (x[1] + 0.2) / r, 2e-3);
    EXPECT_NEAR(v[2], (x[2] - 0.05) / r, 2e-3);
  }
}

TEST(SDFSampler, NarrowBandEqualsClampedDense)
{
  auto sdf = sdftest::DefaultSDF();
  // The twist (the root's second child) divides its value by a constant of its own above 1:
  // the values are a bound, not exact distances.
  ASSERT_GT(sdf->GetChild(1)->GetLocalLipschitz(), 1.0);
  auto dense = MakeSampler(sdf, 70, 90, 60);
  dense->ComputeGradientsOn();
  dense->Update();
  auto band = MakeSampler(sdf, 70, 90, 60);
  band->NarrowBandOn();
  band->ComputeGradientsOn();
  band->Update();
  const float w = static_cast<float>(3.0 *
    std::max({ band->GetOutput()->GetSpacing()[0], band->GetOutput()->GetSpacing()[1],
      band->GetOutput()->GetSpacing()[2] }));
  // A bound with L > 1 proves less than an exact SDF, yet some blocks are skipped.
  EXPECT_GT(band->GetNumberOfSkippedBlocks(), 0) << "L = " << sdf->GetLipschitz();
  vtkFloatArray* d = Distance(dense->GetOutput());
  vtkFloatArray* b = Distance(band->GetOutput());
  vtkDataArray* dg = dense->GetOutput()->GetPointData()->GetArray("Gradient");
  vtkDataArray* bg = band->GetOutput()->GetPointData()->GetArray("Gradient");
  ASSERT_EQ(d->GetNumberOfTuples(), b->GetNumberOfTuples());
  vtkIdType inside = 0;
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
  {
    const float v = d->GetValue(i);
    const float c = b->GetValue(i);
    if (std::abs(v) < w)
    {
      ++inside;
      ASSERT_EQ(c, v) << "in the band, point " << i;
      ASSERT_EQ(bg->GetComponent(i, 0), dg->GetComponent(i, 0));
      ASSERT_EQ(bg->GetComponent(i, 2), dg->GetComponent(i, 2));
    }
    else
    {
      ASSERT_EQ(c, v > 0 ? w : -w) << "outside the band, point " << i;
      ASSERT_EQ(bg->GetComponent(i, 1), 0.0);
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST(SDFSampler, NarrowBandSkipsMostOfASphere)
{
  // An exact SDF: blocks further than a half-diagonal plus the band from the surface go.
  auto sdf = sdftest::Sphere(0.1, 0.0, -0.1, 1.0);
  vtkNew<vtkSDFSampler> dense;
  dense->SetSDF(sdf);
  dense->SetModelBounds(-2, 2, -2, 2, -2, 2);
  dense->SetSampleDimensions(64, 64, 64);
  dense->Update();
  vtkNew<vtkSDFSampler> band;
  band->SetSDF(sdf);
  band->SetModelBounds(-2, 2, -2, 2, -2, 2);
  band->SetSampleDimensions(64, 64, 64);
  band->NarrowBandOn();
  band->SetBandWidth(0.1);
  band->Update();
  EXPECT_EQ(band->GetNumberOfBlocks(), 512);
  EXPECT_GT(band->GetNumberOfSkippedBlocks(), 256);
  vtkFloatArray* d = Distance(dense->GetOutput());
  vtkFloatArray* b = Distance(band->GetOutput());
  for (vtkIdType i = 0; i < d->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(b->GetValue(i), std::max(-0.1f, std::min(0.1f, d->GetValue(i))));
  }
}

TEST(SDFSampler, SubExtentsEqualWhole)
{
  auto sdf = sdftest::DefaultSDF();
  for (bool narrow : { false, true })
  {
    auto whole = MakeSampler(sdf, 41, 53, 37);
    whole->SetNarrowBand(narrow);
    whole->SetBlockSize(4);
    whole->Update();
    vtkImageData* w = whole->GetOutput();
    int wholeExt[6];
    w->GetExtent(wholeExt);

    vtkNew<vtkExtentTranslator> split;
    split->SetWholeExtent(wholeExt);
    split->SetNumberOfPieces(4);
    vtkIdType covered = 0;
    for (int piece = 0; piece < 4; ++piece)
    {
      split->SetPiece(piece);
      split->PieceToExtent();
      int ext[6];
      split->GetExtent(ext);
      auto part = MakeSampler(sdf, 41, 53, 37);
      part->SetNarrowBand(narrow);
      part->SetBlockSize(4);
      part->UpdateExtent(ext);
      vtkImageData* p = part->GetOutput();
      int got[6];
      p->GetExtent(got);
      for (int a = 0; a < 6; ++a)
      {
        ASSERT_EQ(got[a], ext[a]);
      }
      ASSERT_EQ(p->GetOrigin()[1], w->GetOrigin()[1]);
      for (int k = ext[4]; k <= ext[5]; ++k)
      {
        for (int j = ext[2]; j <= ext[3]; ++j)
        {
          for (int i = ext[0]; i <= ext[1]; ++i)
          {
            int ijk[3] = { i, j, k };
            const float a = Distance(p)->GetValue(p->ComputePointId(ijk));
            const float b = Distance(w)->GetValue(w->ComputePointId(ijk));
            ASSERT_EQ(a, b) << "narrow " << narrow << " at " << i << " " << j << " " << k;
            ++covered;
          }
        }
      }
    }
    EXPECT_GE(covered, w->GetNumberOfPoints());
  }
}

TEST(SDFSampler, StreamsThroughThePipeline)
{
  auto sdf = sdftest::DefaultSDF();
  auto sampler = MakeSampler(sdf, 30, 40, 20);
  vtkNew<vtkImageDataStreamer> streamer;
  streamer->SetInputConnection(sampler->GetOutputPort());
  streamer->SetNumberOfStreamDivisions(5);
  streamer->Update();
  auto whole = MakeSampler(sdf, 30, 40, 20);
  whole->Update();
  vtkDataArray* a = streamer->GetOutput()->GetPointData()->GetScalars();
  vtkFloatArray* b = Distance(whole->GetOutput());
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  for (vtkIdType i = 0; i < b->GetNumberOfTuples(); ++i)
  {
    ASSERT_EQ(a->GetTuple1(i), b->GetValue(i));
  }
}

TEST(SDFSampler, SpacingAndSDFBounds)
{
  auto sdf = sdftest::Sphere(1.0, 2.0, 3.0, 0.5);
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetSpacing(0.1);
  sampler->Update();
  vtkImageData* image = sampler->GetOutput();
  double b[6];
  image->GetBounds(b);
  // The SDF's bounds (0.5 .. 1.5 along x), padded by at least two voxels.
  EXPECT_LE(b[0], 0.5 - 0.2 + 1e-9);
  EXPECT_GE(b[1], 1.5 + 0.2 - 1e-9);
  EXPECT_DOUBLE_EQ(image->GetSpacing()[2], 0.1);
  // Every face of the grid lies outside the surface.
  vtkFloatArray* d = Distance(image);
  int dims[3];
  image->GetDimensions(dims);
  for (int j = 0; j < dims[1]; ++j)
  {
    for (int i = 0; i < dims[0]; ++i)
    {
      EXPECT_GT(d->GetValue(j * dims[0] + i), 0.0f);
    }
  }
  // Few points still get at least two voxels of padding.
  sampler->SetSpacing(0, 0, 0);
  sampler->SetSampleDimensions(8, 8, 8);
  sampler->Update();
  image->GetBounds(b);
  EXPECT_LE(b[0], 0.5 - 2 * image->GetSpacing()[0] + 1e-9);
}

TEST(SDFSampler, BadInputsAreErrors)
{
  ErrorCatcher errors;
  vtkNew<vtkSDFSampler> sampler;
  errors.Watch(sampler);
  errors.Watch(sampler->GetExecutive());
  auto expectError = [&](const char* text) { sdftest::ExpectUpdateError(sampler, errors, text); };

  expectError("no SDF");

  auto sdf = sdftest::Sphere(0, 0, 0, 1);
  sampler->SetSDF(sdf);
  sampler->SetSampleDimensions(-4, 10, 10);
  expectError("sample dimensions must be positive");
  sampler->SetSampleDimensions(10, 0, 10);
  expectError("sample dimensions must be positive");

  sampler->SetSampleDimensions(10, 10, 10);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sampler->SetModelBounds(-1, 1, nan, 1, -1, 1);
  expectError("model bounds must be finite");
  sampler->SetModelBounds(-1, 1, 1, 1, -1, 1);
  expectError("model bounds are empty along y");
  sampler->SetModelBounds(2, 1, -1, 1, -1, 1);
  expectError("model bounds are empty along x");

  sampler->SetModelBounds(-1, 1, -1, 1, -1, 1);
  sampler->SetSpacing(nan, nan, nan);
  expectError("spacing must be three positive numbers");
  sampler->SetSpacing(-0.1);
  expectError("spacing must be three positive numbers");
  sampler->SetSpacing(1e-300);
  expectError("too many points");
  sampler->SetSpacing(0, 0, 0);

  // Too large for memory: 2e5^3 floats are 32 PB.
  sampler->SetSampleDimensions(200000, 200000, 200000);
  expectError("available physical memory");
  sampler->SetSampleDimensions(128, 128, 128);
  sampler->SetMemoryLimit(1.0);
  expectError("more than the memory limit of 1 MiB");
  sampler->SetMemoryLimit(0.0);
  // Bounds whose extent overflows a double say so (not "too many points").
  sampler->SetModelBounds(-1e308, 1e308, -1, 1, -1, 1);
  expectError("model bounds (ModelBounds) are too large to sample along x");
  sampler->SetModelBounds(-1, 1, -1, 1, -1, 1);

  // Unbounded SDFs need model bounds; incomplete trees are refused.
  vtkNew<vtkSDFPlane> plane;
  sampler->SetSDF(plane);
  sampler->UseSDFBoundsOn();
  expectError("unbounded");
  vtkNew<vtkSDFBoolean> empty;
  sampler->SetSDF(empty);
  expectError("incomplete");

  // And it recovers.
  sampler->SetSDF(sdf);
  sampler->SetSampleDimensions(9, 9, 9);
  errors.Clear();
  sampler->Update();
  EXPECT_TRUE(errors.Messages.empty()) << errors.All();
  EXPECT_EQ(sampler->GetOutput()->GetNumberOfPoints(), 9 * 9 * 9);
}

TEST(SDFSampler, PrintSelf)
{
  vtkNew<vtkSDFSampler> sampler;
  std::ostringstream os;
  sampler->Print(os);
  EXPECT_NE(os.str().find("NarrowBand"), std::string::npos);
}

TEST(SDFSampler, SDFFromTheInput)
{
  // The tree carried as pipeline data (vtkSDFFieldData) samples like SetSDF()'s, its
  // grid taken from its bounds in RequestData.
  auto sdf = sdftest::DefaultSDF();
  vtkNew<vtkPolyData> proxy;
  std::string error;
  ASSERT_TRUE(vtkSDFFieldData::MakeProxy(sdf, 0.4, nullptr, 0, 1, proxy, error)) << error;
  vtkNew<vtkSDFSampler> fromInput;
  fromInput->SetInputData(proxy);
  fromInput->SetSampleDimensions(20, 30, 16);
  fromInput->Update();
  vtkNew<vtkSDFSampler> direct;
  direct->SetSDF(sdf);
  direct->SetSampleDimensions(20, 30, 16);
  direct->Update();
  vtkImageData* a = fromInput->GetOutput();
  vtkImageData* b = direct->GetOutput();
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_DOUBLE_EQ(a->GetOrigin()[i], b->GetOrigin()[i]);
    EXPECT_DOUBLE_EQ(a->GetSpacing()[i], b->GetSpacing()[i]);
  }
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(Distance(a)->GetValue(i), Distance(b)->GetValue(i));
  }

  ErrorCatcher errors;
  errors.Watch(fromInput);
  errors.Watch(fromInput->GetExecutive());
  fromInput->SetSpacing(0.5);
  fromInput->Update();
  EXPECT_TRUE(errors.Contains("a Spacing needs ModelBounds")) << errors.All();
  errors.Clear();
  fromInput->SetSpacing(0, 0, 0);
  vtkNew<vtkPolyData> plain;
  fromInput->SetInputData(plain);
  fromInput->Update();
  EXPECT_TRUE(errors.Contains("carries no SDF")) << errors.All();
}

TEST(SDFSampler, InputSDFFollowsTheRequestedTimeAndIsCarriedOn)
{
  // The input's SDF (stored at time 0.4) is read at the request's UPDATE_TIME_STEP; the
  // image carries the SDF on with that time, and the input is asked for all of its data.
  sdftest::InputAndDirect<vtkSDFSampler> both(16, 20, 12);
  ASSERT_TRUE(both.Updated);
  vtkPolyData* proxy = both.Proxy;
  vtkSDFSampler* fromInput = both.FromInput;
  vtkSDFSampler* direct = both.Direct;
  vtkImageData* a = fromInput->GetOutput();
  vtkImageData* b = direct->GetOutput();
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  vtkIdType differ = 0;
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
  {
    ASSERT_EQ(Distance(a)->GetValue(i), Distance(b)->GetValue(i));
  }
  vtkNew<vtkSDFSampler> stored;
  stored->SetSDF(sdftest::DefaultSDF(0.4));
  stored->SetSampleDimensions(16, 20, 12);
  stored->Update();
  for (vtkIdType i = 0; i < b->GetNumberOfPoints(); ++i)
  {
    differ += Distance(stored->GetOutput())->GetValue(i) != Distance(b)->GetValue(i);
  }
  EXPECT_GT(differ, 0) << "the scene does not change between t = 0.4 and 1: no test";

  EXPECT_EQ(vtkSDFFieldData::GetSDFText(a), vtkSDFFieldData::GetSDFText(proxy));
  double t = 0.0;
  ASSERT_TRUE(a->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP()));
  EXPECT_EQ(a->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), 1.0);
  EXPECT_TRUE(vtkSDFFieldData::GetTime(a, t));
  EXPECT_FALSE(vtkSDFFieldData::HasSDF(b)) << "SetSDF()'s image carries no SDF";

  fromInput->UpdatePiece(1, 3, 0);
  vtkInformation* in = fromInput->GetInputInformation(0, 0);
  EXPECT_EQ(in->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()), 0);
  EXPECT_EQ(in->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()), 1);
}
