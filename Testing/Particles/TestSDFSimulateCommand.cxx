// `sdftrace simulate`, called as a function from the sdftrace_commands library
// (Tools/sdftraceSimulateCommand.cxx): the .pvd series at the SDF's times, its .vtp steps,
// PNG frames only with --frames, the progress of long runs, the CPU path, and non-zero
// exits with a message on bad arguments.
#include "SDFParticleTestUtilities.h"

#include "sdftraceCommands.h"

#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPoints.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace sdfptest;

namespace
{
int Simulate(std::vector<std::string> args)
{
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  return SimulateCommand(static_cast<int>(argv.size()), argv.data());
}

std::string OutDir(const std::string& name)
{
  const std::string dir = std::string(SDFTRACE_TEST_OUTPUT_DIR) + "/" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

std::string ReadText(const std::string& path)
{
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The timestep attributes of a .pvd, in file order.
std::vector<double> PvdTimes(const std::string& pvd)
{
  std::vector<double> times;
  const std::regex timestep("timestep=\"([^\"]*)\"");
  for (std::sregex_iterator it(pvd.begin(), pvd.end(), timestep), end; it != end; ++it)
  {
    times.push_back(std::stod((*it)[1].str()));
  }
  return times;
}

std::vector<std::string> PNGs(const std::string& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    if (entry.path().extension() == ".png")
    {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A small scene whose own time is 1.25 (a sphere that grows with it).
std::string TimedScene(const std::string& dir)
{
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/timed.json";
  std::ofstream(path) << R"({"sdf": {"type": "sphere", "radius": "1+0.1*t"}, "time": 1.25})";
  return path;
}
}

// The GPU cases, in a suite that `ctest -R Simulate` finds.
class SimulateCommandGPU : public GPUOnly
{
};

TEST_F(SimulateCommandGPU, WritesSeriesAndFramesOfTheDefaultScene)
{
  const std::string dir = OutDir("simulate-default");
  ASSERT_EQ(0,
    Simulate({ "--count", "300", "--steps", "6", "--frames", "3", "--size", "160", "120",
      "--out-dir", dir }));
  const std::string pvd = ReadText(dir + "/particles.pvd");
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("file=\"particles_000006.vtp\""), std::string::npos);
  // The default scene's time is 0.5: the series starts there, as its SDF source does.
  const std::vector<double> times = PvdTimes(pvd);
  ASSERT_EQ(times.size(), 7u);
  for (int k = 0; k <= 6; ++k)
  {
    EXPECT_NEAR(times[k], 0.5 + k / 60.0, 1e-12) << k;
  }
  for (int k = 0; k <= 6; ++k)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "/particles_%06d.vtp", k);
    EXPECT_TRUE(std::filesystem::exists(dir + name)) << name;
  }
  // --frames 3: steps 0, 3 and 6, and no others.
  EXPECT_EQ(PNGs(dir),
    std::vector<std::string>({ "frame_000000.png", "frame_000003.png", "frame_000006.png" }));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir + "/particles_000006.vtp").c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPoints(), 300);
  EXPECT_TRUE(pd->GetPointData()->GetArray("Velocity"));
  EXPECT_TRUE(pd->GetPointData()->GetArray("Radius"));
  EXPECT_TRUE(pd->GetPointData()->GetArray("Id"));
}

TEST(SimulateCommand, CPUPathWritesNoFramesUnlessAsked)
{
  const std::string dir = OutDir("simulate-cpu");
  const std::string scene = std::string(SDFTRACE_SCENES_DIR) + "/csg.json";
  ASSERT_EQ(0,
    Simulate({ scene, "--count", "200", "--steps", "4", "--gpu", "off", "--radius", "0.02", "0.04",
      "--out-dir", dir }));
  EXPECT_TRUE(std::filesystem::exists(dir + "/particles_000004.vtp"));
  EXPECT_TRUE(PNGs(dir).empty());
  // --frames 0 is the default said out loud.
  const std::string zero = OutDir("simulate-cpu-frames0");
  ASSERT_EQ(0,
    Simulate({ scene, "--count", "50", "--steps", "2", "--gpu", "off", "--frames", "0", "--out-dir",
      zero }));
  EXPECT_TRUE(std::filesystem::exists(zero + "/particles_000002.vtp"));
  EXPECT_TRUE(PNGs(zero).empty());
}

TEST(SimulateCommand, SeriesTimesAreTheSDFTimes)
{
  const std::string dir = OutDir("simulate-times");
  const std::string scene = TimedScene(dir);
  ::testing::internal::CaptureStderr();
  const int rc = Simulate(
    { scene, "--count", "50", "--steps", "5", "--dt", "0.1", "--gpu", "off", "--out-dir", dir });
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(0, rc) << err;
  EXPECT_EQ(err.find("step"), std::string::npos) << "a short run reports no progress: " << err;
  const std::vector<double> times = PvdTimes(ReadText(dir + "/particles.pvd"));
  ASSERT_EQ(times.size(), 6u);
  for (int k = 0; k <= 5; ++k)
  {
    EXPECT_NEAR(times[k], 1.25 + 0.1 * k, 1e-12) << k;
    // Each .vtp says the same time as the .pvd (its TimeValue).
    char name[64];
    std::snprintf(name, sizeof(name), "/particles_%06d.vtp", k);
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir + name).c_str());
    reader->Update();
    vtkDataArray* time = reader->GetOutput()->GetFieldData()->GetArray("TimeValue");
    ASSERT_TRUE(time) << name;
    EXPECT_NEAR(time->GetTuple1(0), 1.25 + 0.1 * k, 1e-12) << name;
  }
}

TEST(SimulateCommand, LongRunsReportProgress)
{
  const std::string dir = OutDir("simulate-progress");
  ::testing::internal::CaptureStderr();
  const int rc = Simulate(
    { TimedScene(dir), "--count", "20", "--steps", "120", "--gpu", "off", "--out-dir", dir });
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(0, rc) << err;
  // Every tenth of the 120 steps: 12, 24, ..., 120.
  for (int k = 12; k <= 120; k += 12)
  {
    const std::string line =
      "step " + std::to_string(k) + " of 120 (" + std::to_string(k * 100 / 120) + "%)";
    EXPECT_NE(err.find(line), std::string::npos) << line << " in\n" << err;
  }
  EXPECT_EQ(err.find("step 13 of"), std::string::npos) << err;
}

// --collisions on: the balls of the last step overlap each other less than without; the
// ball options are checked.
TEST(SimulateCommand, CollisionsSeparateTheBalls)
{
  const std::string scene = std::string(SDFTRACE_SCENES_DIR) + "/csg.json";
  double overlap[2] = { 0.0, 0.0 };
  for (int on = 0; on < 2; ++on)
  {
    const std::string dir = OutDir(on ? "simulate-collisions" : "simulate-no-collisions");
    ASSERT_EQ(0,
      Simulate({ scene, "--count", "300", "--steps", "40", "--gpu", "off", "--radius", "0.08",
        "--collisions", on ? "on" : "off", "--ball-restitution", "0.3", "--collision-passes", "6",
        "--out-dir", dir }));
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((dir + "/particles_000040.vtp").c_str());
    reader->Update();
    vtkPoints* points = reader->GetOutput()->GetPoints();
    ASSERT_TRUE(points);
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      for (vtkIdType j = i + 1; j < points->GetNumberOfPoints(); ++j)
      {
        double a[3];
        double b[3];
        points->GetPoint(i, a);
        points->GetPoint(j, b);
        const double d2 = vtkMath::Distance2BetweenPoints(a, b);
        overlap[on] = std::max(overlap[on], 0.16 - std::sqrt(d2));
      }
    }
  }
  std::cout << "largest overlap after 40 steps: " << overlap[0] / 0.08 << " r without, "
            << overlap[1] / 0.08 << " r with --collisions\n";
  EXPECT_GT(overlap[0], 0.5 * 0.08);
  EXPECT_LT(overlap[1], 0.1 * overlap[0]);
  const std::string dir = OutDir("simulate-collisions-bad");
  EXPECT_NE(0, Simulate({ "--ball-restitution", "1.5", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--collision-passes", "0", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--collisions", "sometimes", "--out-dir", dir }));
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles.pvd"));
}

TEST(SimulateCommand, BadArgumentsFail)
{
  const std::string dir = OutDir("simulate-bad");
  EXPECT_NE(0, Simulate({ "--count", "0", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--dt", "-1", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--restitution", "2", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--radius", "0", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--emitter", "1", "0", "0", "1", "0", "1", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--frobnicate" }));
  EXPECT_NE(0, Simulate({ "--frames", "-1", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "--frames", "on", "--out-dir", dir })); // a count, not a switch
  EXPECT_NE(0, Simulate({ "--frame-every", "2", "--out-dir", dir }));
  EXPECT_NE(0, Simulate({ "/no/such/scene.json", "--gpu", "off", "--out-dir", dir }));
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles.pvd"));
}

// A --dt whose steps leave the float range the simulation runs in is refused up front
// (every ball would be inf or NaN, or never move), naming --dt.
TEST(SimulateCommand, TimeStepsBeyondTheFloatRangeFail)
{
  const std::string dir = OutDir("simulate-dt");
  for (const char* dt : { "1e300", "1e-60" })
  {
    ::testing::internal::CaptureStderr();
    const int rc =
      Simulate({ "--count", "50", "--steps", "3", "--dt", dt, "--gpu", "off", "--out-dir", dir });
    const std::string err = ::testing::internal::GetCapturedStderr();
    EXPECT_EQ(rc, 1) << err;
    EXPECT_NE(err.find("is out of the float range"), std::string::npos) << err;
    EXPECT_NE(err.find("--dt"), std::string::npos) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles.pvd"));
}

// More balls than memory: refused before allocating, naming --count.
TEST(SimulateCommand, TooManyBallsAreRefused)
{
  const std::string dir = OutDir("simulate-count");
  ::testing::internal::CaptureStderr();
  const int rc = Simulate({ "--count", "2e9", "--steps", "1", "--gpu", "off", "--out-dir", dir });
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, 1) << err;
  EXPECT_NE(err.find("GiB"), std::string::npos) << err;
  EXPECT_NE(err.find("(--count)"), std::string::npos) << err;
}
