// `sdftrace simulate`, called as a function from the sdftrace_commands library
// (Tools/sdftraceSimulateCommand.cxx): the .pvd series, its .vtp steps and PNG frames,
// the CPU path, and non-zero exits with a message on bad arguments.
#include "SDFParticleTestUtilities.h"

#include "sdftraceCommands.h"

#include "vtkXMLPolyDataReader.h"

#include <filesystem>
#include <fstream>
#include <sstream>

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
}

TEST_F(GPUOnly, WritesSeriesAndFramesOfTheDefaultScene)
{
  const std::string dir = OutDir("simulate-default");
  ASSERT_EQ(0,
    Simulate({ "--count", "300", "--steps", "6", "--frame-every", "3", "--size", "160", "120",
      "--out-dir", dir }));
  const std::string pvd = ReadText(dir + "/particles.pvd");
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("file=\"particles_000006.vtp\""), std::string::npos);
  for (int k = 0; k <= 6; ++k)
  {
    char name[64];
    std::snprintf(name, sizeof(name), "/particles_%06d.vtp", k);
    EXPECT_TRUE(std::filesystem::exists(dir + name)) << name;
  }
  for (int k : { 0, 3, 6 })
  {
    char name[64];
    std::snprintf(name, sizeof(name), "/frame_%06d.png", k);
    EXPECT_TRUE(std::filesystem::exists(dir + name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000001.png"));
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((dir + "/particles_000006.vtp").c_str());
  reader->Update();
  vtkPolyData* pd = reader->GetOutput();
  EXPECT_EQ(pd->GetNumberOfPoints(), 300);
  EXPECT_TRUE(pd->GetPointData()->GetArray("Velocity"));
  EXPECT_TRUE(pd->GetPointData()->GetArray("Radius"));
  EXPECT_TRUE(pd->GetPointData()->GetArray("Id"));
}

TEST(SimulateCommand, CPUPathWithoutFrames)
{
  const std::string dir = OutDir("simulate-cpu");
  const std::string scene = std::string(SDFTRACE_SCENES_DIR) + "/csg.json";
  ASSERT_EQ(0,
    Simulate({ scene, "--count", "200", "--steps", "4", "--gpu", "off", "--frames", "off",
      "--radius", "0.02", "0.04", "--out-dir", dir }));
  EXPECT_TRUE(std::filesystem::exists(dir + "/particles_000004.vtp"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000000.png"));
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
  EXPECT_NE(0, Simulate({ "/no/such/scene.json", "--gpu", "off", "--out-dir", dir }));
  EXPECT_FALSE(std::filesystem::exists(dir + "/particles.pvd"));
}
