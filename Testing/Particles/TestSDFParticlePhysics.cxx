// Physics invariants of vtkSDFParticleFilter on both paths (CPU reference and GPU
// ping-pong): no penetration in concave corners, no tunnelling through a thin plate,
// energy conserved by elastic bounces and never gained otherwise, resting contact
// without jitter.
#include "SDFParticleTestUtilities.h"

using namespace sdfptest;

namespace
{
const double G[3] = { 0.0, -9.81, 0.0 };

/** Balls dropped over the crevice around a sphere on the floor and into a room's corners. */
Seeds CornerSeeds(unsigned int seed, int n, double r)
{
  Seeds s;
  for (int i = 0; i < n; ++i)
  {
    const double x = -0.95 + 1.9 * Random01(seed);
    const double z = -0.95 + 1.9 * Random01(seed);
    const double y = 0.2 + 1.5 * Random01(seed);
    // Thrown toward the corners and the crevice.
    const double vx = (x < 0 ? -1.0 : 1.0) * 2.0 * Random01(seed);
    const double vz = (z < 0 ? -1.0 : 1.0) * 2.0 * Random01(seed);
    s.Add(x, y, z, vx, -1.0 * Random01(seed), vz, r);
  }
  return s;
}
}

//------------------------------------------------------------------------------
// No penetration after any step, in a room (edges, corners) with a sphere on its floor.
TEST_P(BothPaths, NoPenetrationInConcaveCorners)
{
  auto room = RoomScene(1.0);
  auto sphere = vtkSmartPointer<vtkSDFSphere>::New();
  sphere->SetCenter(0, 0.5, 0);
  sphere->SetRadius(0.5);
  auto scene = vtkSmartPointer<vtkSDFBoolean>::New();
  scene->AddChild(room);
  scene->AddChild(sphere);

  const double r = 0.04;
  // Some seeds overlap the sphere: the first step pushes them out.
  auto seeds = CornerSeeds(7u, 512, r).ToPolyData();
  auto f = MakeFilter(scene, this->GPU());
  f->SetSeedsData(seeds);
  f->SetRestitution(0.6);
  f->SetFriction(0.3);
  double worst = 1e30;
  for (int k = 1; k <= 120; ++k)
  {
    Balls b = StepTo(f, k);
    ASSERT_EQ(b.Size(), 512u);
    size_t which = 0;
    const double c = MinimumClearance(b, scene, &which);
    worst = std::min(worst, c);
    ASSERT_GE(c, -1e-4) << "step " << k << ": ball " << which << " at (" << b.P[3 * which] << ", "
                        << b.P[3 * which + 1] << ", " << b.P[3 * which + 2] << ") penetrates by "
                        << -c << " radii";
  }
  std::cout << "smallest clearance over 120 steps: " << worst << " radii\n";
}

//------------------------------------------------------------------------------
// Balls at 10 radii per step against a plate 0.2 radii thick: none crosses it.
TEST_P(BothPaths, NoTunnellingThroughThinPlate)
{
  const double r = 0.05;
  auto plate = PlateScene(0.1 * r);
  Seeds s;
  unsigned int seed = 3u;
  const double speed = 10.0 * r * 60.0; // 10 radii per 1/60 s step
  for (int i = 0; i < 256; ++i)
  {
    // Downward, at up to 45 degrees from the normal, from 0.2 .. 1.2 above the plate: all
    // reach it within its edges.
    const double a = 0.785 * Random01(seed);
    const double phi = 6.2831853 * Random01(seed);
    s.Add(-0.5 + Random01(seed), 0.2 + Random01(seed), -0.5 + Random01(seed),
      speed * std::sin(a) * std::cos(phi), -speed * std::cos(a),
      speed * std::sin(a) * std::sin(phi), r);
  }
  auto f = MakeFilter(plate, this->GPU());
  f->SetSeedsData(s.ToPolyData());
  f->SetGravity(0, 0, 0);
  f->SetSubSteps(1);
  f->SetRestitution(1.0);
  f->SetFriction(0.0);
  int bounced = 0;
  for (int k = 1; k <= 60; ++k)
  {
    Balls b = StepTo(f, k);
    ASSERT_EQ(b.Size(), 256u);
    bounced = 0;
    for (size_t i = 0; i < b.Size(); ++i)
    {
      const double x = b.P[3 * i];
      const double z = b.P[3 * i + 2];
      if (std::abs(x) < 2.0 && std::abs(z) < 2.0)
      {
        ASSERT_GT(b.P[3 * i + 1], 0.0) << "ball " << i << " crossed the plate at step " << k;
      }
      bounced += b.V[3 * i + 1] > 0.0f ? 1 : 0;
    }
    ASSERT_GE(MinimumClearance(b, plate), -1e-4) << "step " << k;
  }
  // Every ball was thrown at the plate; all must have come back up.
  EXPECT_EQ(bounced, 256);
}

//------------------------------------------------------------------------------
// Restitution 1, no friction: the total energy of balls bouncing in a room (walls,
// floor, edges) stays within 1% over 10 s.
TEST_P(BothPaths, ElasticBouncesConserveEnergy)
{
  const double r = 0.05;
  Seeds s;
  unsigned int seed = 11u;
  for (int i = 0; i < 256; ++i)
  {
    s.Add(-0.8 + 1.6 * Random01(seed), 0.3 + 1.2 * Random01(seed), -0.8 + 1.6 * Random01(seed),
      -2.0 + 4.0 * Random01(seed), -1.0 + 2.0 * Random01(seed), -2.0 + 4.0 * Random01(seed), r);
  }
  auto room = RoomScene(1.0);
  s.RemoveOverlaps(room);
  auto f = MakeFilter(room, this->GPU());
  f->SetSeedsData(s.ToPolyData());
  f->SetRestitution(1.0);
  f->SetFriction(0.0);
  f->SetSubSteps(4);
  Balls b0 = StepTo(f, 0);
  double e0 = 0.0;
  for (size_t i = 0; i < b0.Size(); ++i)
  {
    e0 += Energy(b0, i, G, r);
  }
  double worst = 0.0;
  double worstBall = 0.0;
  for (int k = 30; k <= 600; k += 30)
  {
    Balls b = StepTo(f, k);
    double e = 0.0;
    for (size_t i = 0; i < b.Size(); ++i)
    {
      const double ei = Energy(b, i, G, r);
      const double e0i = Energy(b0, i, G, r);
      worstBall = std::max(worstBall, std::abs(ei - e0i) / e0i);
      e += ei;
    }
    worst = std::max(worst, std::abs(e - e0) / e0);
    ASSERT_LE(std::abs(e - e0), 0.01 * e0) << "at t = " << b.Time << " s";
  }
  std::cout << "largest relative change of the total energy over 10 s: " << worst
            << "; of one ball's: " << worstBall << "\n";
}

//------------------------------------------------------------------------------
// Restitution below 1, with friction: no ball ever gains energy from one step to the next
// (beyond float rounding of the potential: 1e-6 of its energy scale).
TEST_P(BothPaths, InelasticBouncesNeverGainEnergy)
{
  auto scene = SphereOnFloorScene();
  const double r = 0.04;
  Seeds s;
  unsigned int seed = 5u;
  for (int i = 0; i < 256; ++i)
  {
    s.Add(-1.0 + 2.0 * Random01(seed), 0.1 + 1.5 * Random01(seed), -1.0 + 2.0 * Random01(seed),
      -1.0 + 2.0 * Random01(seed), 0.0, -1.0 + 2.0 * Random01(seed), r);
  }
  s.RemoveOverlaps(scene); // a seed pushed out of the sphere would gain energy
  auto f = MakeFilter(scene, this->GPU());
  f->SetSeedsData(s.ToPolyData());
  f->SetRestitution(0.7);
  f->SetFriction(0.2);
  Balls prev = StepTo(f, 0);
  double largestGain = 0.0;
  for (int k = 1; k <= 240; ++k)
  {
    Balls b = StepTo(f, k);
    for (size_t i = 0; i < b.Size(); ++i)
    {
      const double scale = 9.81 * 2.0;
      const double gain = (Energy(b, i, G) - Energy(prev, i, G)) / scale;
      largestGain = std::max(largestGain, gain);
      ASSERT_LE(gain, 1e-6) << "ball " << i << " gained energy at step " << k;
    }
    prev = b;
  }
  std::cout << "largest relative gain in one step: " << largestGain << "\n";
}

//------------------------------------------------------------------------------
// A ball at rest on the floor, on a slope steep enough to slide without friction but
// held by it, and in a room's corner (where the SDF gradient at the centre blends three
// walls) stays where it is: 1e-5 r in the first second and in the nine after it.
TEST_P(BothPaths, RestingBallsDoNotJitter)
{
  struct Case
  {
    const char* Name;
    vtkSmartPointer<vtkSDFNode> Scene;
    double P[3];
    double Friction;
    double Settle; // allowed displacement during the first second
  };
  const double r = 0.05;
  const double a = 20.0 * 3.14159265358979323846 / 180.0;
  std::vector<Case> cases;
  cases.push_back({ "floor", FloorScene(), { 0.3, r, -0.2 }, 0.0, 1e-5 });
  cases.push_back({ "floor with friction", FloorScene(), { 0.3, r, -0.2 }, 0.5, 1e-5 });
  cases.push_back({ "slope 20 degrees, friction 0.5", SlopeScene(20.0),
    { -std::sin(a) * r + 0.1 * std::cos(a), std::cos(a) * r + 0.1 * std::sin(a), 0.0 }, 0.5,
    1e-5 });
  cases.push_back({ "room corner", RoomScene(1.0), { -1.0 + r, r, -1.0 + r }, 0.3, 1e-5 });
  for (Case& c : cases)
  {
    SCOPED_TRACE(c.Name);
    Seeds s;
    s.Add(c.P[0], c.P[1], c.P[2], 0, 0, 0, r);
    auto f = MakeFilter(c.Scene, this->GPU());
    f->SetSeedsData(s.ToPolyData());
    f->SetRestitution(0.5);
    f->SetFriction(c.Friction);
    const Balls b0 = StepTo(f, 0);
    const Balls b1 = StepTo(f, 60);
    auto distance = [&](const Balls& x, const Balls& y)
    {
      double d2 = 0.0;
      for (int i = 0; i < 3; ++i)
      {
        d2 += (x.P[i] - y.P[i]) * (x.P[i] - y.P[i]);
      }
      return std::sqrt(d2) / r;
    };
    const double settle = distance(b1, b0);
    double drift = 0.0;
    double speed = 0.0;
    for (int k = 120; k <= 600; k += 60)
    {
      Balls b = StepTo(f, k);
      ASSERT_EQ(b.Size(), 1u);
      drift = std::max(drift, distance(b, b1));
      speed =
        std::max<double>(speed, std::sqrt(b.V[0] * b.V[0] + b.V[1] * b.V[1] + b.V[2] * b.V[2]));
    }
    std::cout << c.Name << ": settled by " << settle << " radii in 1 s, then moved " << drift
              << " radii in 9 s (speed at most " << speed << ")\n";
    EXPECT_LE(settle, c.Settle);
    EXPECT_LE(drift, 1e-5);
  }
}

//------------------------------------------------------------------------------
// A floor rising at 0.5 m/s (a time expression, AnimateSDF on) lifts the balls resting on
// it: they ride on it, never inside it.
TEST_P(BothPaths, MovingSDFCarriesBalls)
{
  auto floor = vtkSmartPointer<vtkSDFPlane>::New();
  floor->SetNormal(0, 1, 0);
  ASSERT_TRUE(floor->SetParameterExpression("offset", 0, "0.5*t"));
  const double r = 0.05;
  Seeds s;
  for (int i = 0; i < 64; ++i)
  {
    s.Add(-0.8 + 0.2 * (i % 8), r, -0.8 + 0.2 * (i / 8), 0, 0, 0, r);
  }
  auto f = MakeFilter(floor, this->GPU());
  f->SetSeedsData(s.ToPolyData());
  f->SetRestitution(0.0);
  for (int k = 1; k <= 60; ++k)
  {
    Balls b = StepTo(f, k);
    floor->SetTime(k * f->GetTimeStep()); // the floor where step k leaves it
    ASSERT_GE(MinimumClearance(b, floor), -1e-4) << "step " << k;
    if (k == 60)
    {
      for (size_t i = 0; i < b.Size(); ++i)
      {
        // Pushed by the floor at 0.5 + r, within a step's rise.
        EXPECT_NEAR(b.P[3 * i + 1], 0.5 + r, 0.5 / 60.0 + 1e-3) << "ball " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Particles, BothPaths, ::testing::Values(false, true), PathName);
