/**
 * @file   SDFParticleTestUtilities.h
 * @brief  Helpers of the particle tests: a fixture parameterised by the path (CPU or GPU),
 *         small scenes with concave corners, seed sets, per-step read-out of the balls and
 *         their energy, and an ErrorEvent catcher.
 *
 * GPU cases disable floating-point exceptions first (Mesa's llvmpipe trips them) and hold
 * one X connection for the process (see SDFParticleTestUtilities.cxx).
 */
#ifndef SDFParticleTestUtilities_h
#define SDFParticleTestUtilities_h

#include "SDFTestOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleFilter.h"
#include "vtkSDFPlane.h"
#include "vtkSDFSphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sdfptest
{

/** Disables floating-point traps (Mesa) and, for the GPU, holds the X display. */
void PrepareProcess(bool gpu);

/** Fixture of the cases run on both paths: GetParam() is true for the GPU. */
class BothPaths : public ::testing::TestWithParam<bool>
{
protected:
  void SetUp() override { PrepareProcess(this->GetParam()); }
  bool GPU() const { return this->GetParam(); }
};

/** Fixture of GPU-only cases. */
class GPUOnly : public ::testing::Test
{
protected:
  void SetUp() override { PrepareProcess(true); }
};

inline std::string PathName(const ::testing::TestParamInfo<bool>& info)
{
  return info.param ? "GPU" : "CPU";
}

//------------------------------------------------------------------------------
// Scenes.

/** The floor y = 0 (solid below). */
vtkSmartPointer<vtkSDFNode> FloorScene();

/** A sphere (radius 0.5) resting on the floor: a ring-shaped concave crevice around it. */
vtkSmartPointer<vtkSDFNode> SphereOnFloorScene();

/** The inside of a closed box room, half size `half` (walls 0.2 thick): concave edges and
 * eight corners. */
vtkSmartPointer<vtkSDFNode> RoomScene(double half = 1.0);

/** A horizontal plate |y| <= halfThickness, |x|, |z| <= 2. */
vtkSmartPointer<vtkSDFNode> PlateScene(double halfThickness);

/** A plane through the origin tilted by `degrees` about Z (solid below). */
vtkSmartPointer<vtkSDFNode> SlopeScene(double degrees);

//------------------------------------------------------------------------------
/** Seeds: points with "Velocity" and "Radius" arrays. */
struct Seeds
{
  std::vector<double> P, V, R;
  void Add(double x, double y, double z, double vx, double vy, double vz, double r)
  {
    // push_back, not insert of a list: GCC 12 warns falsely about the latter.
    for (double c : { x, y, z })
    {
      P.push_back(c);
    }
    for (double c : { vx, vy, vz })
    {
      V.push_back(c);
    }
    R.push_back(r);
  }
  size_t Size() const { return R.size(); }
  /** Drops the seeds that overlap the SDF (sdf(centre) < r). */
  Seeds& RemoveOverlaps(vtkSDFNode* sdf);
  vtkSmartPointer<vtkPolyData> ToPolyData() const;
};

/** Deterministic pseudo-random numbers in [0, 1) for test set-ups. */
double Random01(unsigned int& state);

//------------------------------------------------------------------------------
/** The balls of one output step. */
struct Balls
{
  std::vector<float> P, V, R; // 3, 3, 1 per ball
  std::vector<long long> Id;
  double Time = 0.0;
  size_t Size() const { return R.size(); }
};

/** Reads the filter's current output. */
Balls Read(vtkSDFParticleFilter* filter);

/** Updates the filter to step k (time k * TimeStep) and reads it; fails the test on error. */
Balls StepTo(vtkSDFParticleFilter* filter, int k);

/** 0.5 |v|^2 - g . p of ball i (per unit mass), relative to height `floor`. */
double Energy(const Balls& b, size_t i, const double g[3], double floorY = 0.0);

/** Smallest (sdf(centre) - r) / r over the balls (the node at its current time). */
double MinimumClearance(const Balls& b, vtkSDFNode* sdf, size_t* worst = nullptr);

/** Writes an RGB image (rows from the bottom) under the test output folder. */
void WritePNG(const std::vector<unsigned char>& rgb, int w, int h, const std::string& name);

/** A filter on the given path with the defaults the tests share. */
vtkSmartPointer<vtkSDFParticleFilter> MakeFilter(vtkSDFNode* sdf, bool gpu);

/** The shared catcher (Testing/Core/SDFTestOutput.h). */
using sdftest::ErrorCatcher;
}

#endif
