// vtkSDFParticleFilter's ball-ball collisions (BallCollisions): balls settled in a box do
// not overlap, elastic collisions keep momentum and energy, the GPU pass agrees with the
// CPU reference, collisions off is the run without them bit for bit, pieces simulate every
// ball, and bad parameters are errors.
#include "SDFParticleTestUtilities.h"

#include <cmath>
#include <cstring>
#include <iostream>

using namespace sdfptest;

namespace
{
const double R = 0.05;

// 7 x 7 x 7 balls on a lattice (spacing 0.28 across, 0.16 up; none touching), jittered,
// inside the room RoomScene(1.0) (x, z in [-1, 1], y in [0, 2]), with small random
// velocities. Settled, they cover about three quarters of the floor in one layer, with a
// few on top of others along the walls.
Seeds RoomLattice(unsigned int seed = 3u)
{
  Seeds s;
  for (int k = 0; k < 7; ++k)
  {
    for (int j = 0; j < 7; ++j)
    {
      for (int i = 0; i < 7; ++i)
      {
        s.Add(-0.84 + 0.28 * i + 0.02 * (Random01(seed) - 0.5),
          0.1 + 0.16 * k + 0.02 * (Random01(seed) - 0.5),
          -0.84 + 0.28 * j + 0.02 * (Random01(seed) - 0.5), Random01(seed) - 0.5,
          Random01(seed) - 0.5, Random01(seed) - 0.5, R);
      }
    }
  }
  return s;
}

// 7 x 7 x 7 balls on a lattice of spacing 0.3 around (0, 10.9, 0), far above the floor,
// velocities up to 1 per axis: a gas of balls that only meet each other.
Seeds Gas(unsigned int seed = 5u)
{
  Seeds s;
  for (int k = 0; k < 7; ++k)
  {
    for (int j = 0; j < 7; ++j)
    {
      for (int i = 0; i < 7; ++i)
      {
        s.Add(-0.9 + 0.3 * i, 10.0 + 0.3 * k, -0.9 + 0.3 * j, 2.0 * Random01(seed) - 1.0,
          2.0 * Random01(seed) - 1.0, 2.0 * Random01(seed) - 1.0, R);
      }
    }
  }
  return s;
}

// The largest overlap r_i + r_j - |c_i - c_j| over all pairs (0 when none).
double LargestOverlap(const Balls& b)
{
  double worst = 0.0;
  for (size_t i = 0; i < b.Size(); ++i)
  {
    for (size_t j = i + 1; j < b.Size(); ++j)
    {
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double d = double(b.P[3 * i + c]) - b.P[3 * j + c];
        d2 += d * d;
      }
      worst = std::max(worst, double(b.R[i]) + b.R[j] - std::sqrt(d2));
    }
  }
  return worst;
}

struct Totals
{
  double Momentum[3] = { 0.0, 0.0, 0.0 };
  double Speeds = 0.0; // the sum of |v|
  double Kinetic = 0.0;
};

Totals Sum(const Balls& b)
{
  Totals t;
  for (size_t i = 0; i < b.Size(); ++i)
  {
    double v2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      t.Momentum[c] += b.V[3 * i + c];
      v2 += double(b.V[3 * i + c]) * b.V[3 * i + c];
    }
    t.Speeds += std::sqrt(v2);
    t.Kinetic += 0.5 * v2;
  }
  return t;
}

vtkSmartPointer<vtkSDFParticleFilter> Colliding(vtkSDFNode* sdf, const Seeds& s, bool gpu)
{
  auto f = MakeFilter(sdf, gpu);
  f->SetSeedsData(s.ToPolyData());
  f->BallCollisionsOn();
  return f;
}

bool SameBits(const Balls& a, const Balls& b)
{
  return a.Size() == b.Size() &&
    std::memcmp(a.P.data(), b.P.data(), a.P.size() * sizeof(float)) == 0 &&
    std::memcmp(a.V.data(), b.V.data(), a.V.size() * sizeof(float)) == 0;
}
}

//------------------------------------------------------------------------------
// 343 balls dropped into a box settle for 5 s: no two overlap by more than 1% of the radius
// (without collisions they pass through each other), and none is inside a wall by more
// than 5% of its radius (a ball its neighbours push into a wall is pushed out at once).
TEST_P(BothPaths, SettledBallsDoNotOverlap)
{
  auto room = RoomScene(1.0);
  const Seeds s = RoomLattice();
  auto f = Colliding(room, s, this->GPU());
  const Balls b = StepTo(f, 300);
  ASSERT_EQ(b.Size(), s.Size());
  const double overlap = LargestOverlap(b);
  const double clearance = MinimumClearance(b, room);
  std::cout << "after 5 s: largest overlap " << overlap / R << " r, smallest SDF clearance "
            << clearance << " r\n";
  EXPECT_LE(overlap, 0.01 * R);
  EXPECT_GE(clearance, -0.05);
  auto off = MakeFilter(room, this->GPU());
  off->SetSeedsData(s.ToPolyData());
  EXPECT_GE(LargestOverlap(StepTo(off, 300)), 0.5 * R);
}

//------------------------------------------------------------------------------
// Two pairs of balls, head-on and off-centre, restitution 1, no gravity: each pair meets
// alone, and keeps its momentum and kinetic energy to float rounding; head-on, the two
// balls swap their velocities.
TEST_P(BothPaths, IsolatedPairsAreElastic)
{
  Seeds s;
  s.Add(0.0, 10.0, 0.0, 1.0, 0.0, 0.0, R);
  s.Add(0.15, 10.0, 0.0, -1.0, 0.0, 0.0, R);
  s.Add(0.6, 10.0, 0.0, 1.0, 0.0, 0.0, R);
  s.Add(0.75, 10.03, 0.0, -1.0, 0.0, 0.0, R);
  auto f = Colliding(FloorScene(), s, this->GPU());
  f->SetGravity(0.0, 0.0, 0.0);
  f->SetBallRestitution(1.0);
  const Balls b = StepTo(f, 8);
  EXPECT_NEAR(b.V[0], -1.0f, 1e-6f);
  EXPECT_NEAR(b.V[3], 1.0f, 1e-6f);
  EXPECT_LT(b.V[6], 0.9f); // the off-centre pair turned
  EXPECT_GT(std::abs(b.V[7]), 0.1f);
  const Totals t = Sum(b);
  EXPECT_NEAR(t.Kinetic, 2.0, 2e-6);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(t.Momentum[c], 0.0, 1e-6);
  }
}

//------------------------------------------------------------------------------
// Restitution 1, no gravity, no walls within reach: over 60 steps about half of the balls
// collide; the total momentum stays within 1e-5 of the sum of the speeds and the kinetic
// energy within 2%. The energy is lost where a ball meets two others in the same step:
// the Jacobi passes resolve such a cluster partly inelastically.
TEST_P(BothPaths, ElasticCollisionsKeepMomentumAndEnergy)
{
  const Seeds s = Gas();
  auto f = Colliding(FloorScene(), s, this->GPU());
  f->SetGravity(0.0, 0.0, 0.0);
  f->SetBallRestitution(1.0);
  const Totals t0 = Sum(StepTo(f, 0));
  const Balls b = StepTo(f, 60);
  const Totals t = Sum(b);
  double drift = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    drift = std::max(drift, std::abs(t.Momentum[c] - t0.Momentum[c]));
  }
  const double energy = std::abs(t.Kinetic - t0.Kinetic) / t0.Kinetic;
  std::cout << "after 60 steps: momentum drift " << drift / t0.Speeds
            << " of the sum of speeds, kinetic energy change " << energy << "\n";
  EXPECT_LE(drift, 1e-5 * t0.Speeds);
  EXPECT_LE(energy, 2e-2);
  // The balls did collide: many velocities differ from the run without collisions.
  auto off = MakeFilter(FloorScene(), this->GPU());
  off->SetSeedsData(s.ToPolyData());
  off->SetGravity(0.0, 0.0, 0.0);
  const Balls free = StepTo(off, 60);
  size_t changed = 0;
  for (size_t i = 0; i < b.Size(); ++i)
  {
    changed += b.V[3 * i] != free.V[3 * i] ? 1 : 0;
  }
  EXPECT_GE(changed, b.Size() / 3);
}

//------------------------------------------------------------------------------
// Collisions off (the default) ignore the other ball settings: the run is the one without
// them, bit for bit, also after a run with them on.
TEST_P(BothPaths, CollisionsOffIsTheRunWithout)
{
  auto room = RoomScene(1.0);
  const Seeds s = RoomLattice();
  auto plain = MakeFilter(room, this->GPU());
  plain->SetSeedsData(s.ToPolyData());
  const Balls reference = StepTo(plain, 40);
  auto f = MakeFilter(room, this->GPU());
  f->SetSeedsData(s.ToPolyData());
  EXPECT_FALSE(f->GetBallCollisions());
  f->SetBallRestitution(1.0);
  f->SetBallCollisionIterations(9);
  EXPECT_TRUE(SameBits(StepTo(f, 40), reference));
  f->BallCollisionsOn();
  EXPECT_FALSE(SameBits(StepTo(f, 40), reference));
  f->BallCollisionsOff();
  EXPECT_TRUE(SameBits(StepTo(f, 40), reference));
}

//------------------------------------------------------------------------------
// Pieces with collisions on: each simulates every ball and outputs its run of them, so
// together they are the one-piece run, every ball once, bit for bit.
TEST_P(BothPaths, PiecesSimulateEveryBall)
{
  auto room = RoomScene(1.0);
  const Seeds s = RoomLattice();
  const Balls all = StepTo(Colliding(room, s, this->GPU()), 30);
  for (int pieces : { 2, 3 })
  {
    std::vector<int> seen(all.Size(), 0);
    for (int piece = 0; piece < pieces; ++piece)
    {
      auto f = Colliding(room, s, this->GPU());
      ASSERT_TRUE(f->UpdateTimeStep(30 * f->GetTimeStep(), piece, pieces));
      const Balls b = Read(f);
      EXPECT_NEAR(double(b.Size()), double(all.Size()) / pieces, 1.0);
      for (size_t i = 0; i < b.Size(); ++i)
      {
        const auto id = static_cast<size_t>(b.Id[i]);
        ASSERT_LT(id, all.Size());
        ++seen[id];
        for (int c = 0; c < 3; ++c)
        {
          ASSERT_EQ(b.P[3 * i + c], all.P[3 * id + c]) << "ball " << id;
          ASSERT_EQ(b.V[3 * i + c], all.V[3 * id + c]) << "ball " << id;
        }
      }
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(all.Size()));
  }
}

//------------------------------------------------------------------------------
TEST_P(BothPaths, BadBallParametersAreErrors)
{
  auto f = Colliding(FloorScene(), RoomLattice(), this->GPU());
  for (double e : { -0.1, 1.5 })
  {
    f->SetBallRestitution(e);
    ErrorCatcher errors(f);
    EXPECT_FALSE(f->UpdateTimeStep(0.0));
    EXPECT_TRUE(errors.Contains("BallRestitution must be in [0, 1]")) << errors.All();
  }
  f->SetBallRestitution(0.5);
  f->SetBallCollisionIterations(0);
  ErrorCatcher errors(f);
  EXPECT_FALSE(f->UpdateTimeStep(0.0));
  EXPECT_TRUE(errors.Contains("BallCollisionIterations must be >= 1")) << errors.All();
}

//------------------------------------------------------------------------------
// The GPU pass (cell list sorted on the GPU) and the CPU reference agree within 1e-3 r
// after 30 steps of balls falling into a pile, where most of them touch; two GPU runs are
// identical bit for bit.
TEST_F(GPUOnly, GPUCollisionsAgreeWithCPU)
{
  auto room = RoomScene(1.0);
  const Seeds s = RoomLattice();
  Balls out[3];
  for (int run = 0; run < 3; ++run)
  {
    out[run] = StepTo(Colliding(room, s, run > 0), 30);
  }
  double worst = 0.0;
  for (size_t i = 0; i < 3 * out[0].Size(); ++i)
  {
    worst = std::max(worst, std::abs(double(out[0].P[i]) - out[1].P[i]));
  }
  std::cout << "largest GPU/CPU coordinate difference after 30 steps: " << worst / R
            << " r; largest overlap " << LargestOverlap(out[1]) / R << " r\n";
  EXPECT_LE(worst, 1e-3 * R);
  EXPECT_TRUE(SameBits(out[1], out[2]));
}

INSTANTIATE_TEST_SUITE_P(Particles, BothPaths, ::testing::Values(false, true), PathName);
