// The `sdftrace vdb` and `sdftrace vdb-import` commands, called as the functions the
// tool dispatches to (Tools/sdftraceVdbCommands.cxx): outputs and every bad argument.
#include "sdftraceCommands.h"

#include "SDFTestOutput.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataReader.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
using sdftest::FileExists;
using sdftest::OutputPath;

int RunCommand(int (*command)(int, char**), std::vector<std::string> args)
{
  std::vector<char*> argv;
  for (std::string& a : args)
  {
    argv.push_back(&a[0]);
  }
  argv.push_back(nullptr);
  return command(static_cast<int>(args.size()), argv.data());
}

TEST(OpenVDBCommands, DefaultSceneToVdbAndBack)
{
  const std::string vdb = OutputPath("cli_default.vdb");
  const std::string vti = OutputPath("cli_default.vti");
  std::remove(vdb.c_str());
  std::remove(vti.c_str());
  ASSERT_EQ(RunCommand(VdbCommand, { "--voxel-size", "0.25", "--name", "seed", "--out", vdb }), 0);
  openvdb::initialize();
  openvdb::io::File file(vdb);
  file.open(false);
  openvdb::GridBase::Ptr g = file.readGrid("seed");
  file.close();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_GT(g->activeVoxelCount(), 1000u);
  EXPECT_DOUBLE_EQ(g->voxelSize()[0], 0.25);

  ASSERT_EQ(RunCommand(VdbImportCommand, { vdb, "--out", vti }), 0);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->SetFileName(vti.c_str());
  reader->Update();
  vtkImageData* im = reader->GetOutput();
  ASSERT_TRUE(im->GetPointData()->GetArray("Distance"));
  const openvdb::CoordBBox box = g->evalActiveVoxelBoundingBox();
  EXPECT_EQ(im->GetNumberOfPoints(), static_cast<vtkIdType>(box.volume()));
  EXPECT_DOUBLE_EQ(im->GetSpacing()[0], 0.25);
}

TEST(OpenVDBCommands, SceneFileOptions)
{
  const std::string vdb = OutputPath("cli_csg.vdb");
  ASSERT_EQ(RunCommand(VdbCommand,
              { std::string(SDFTRACE_SCENES_DIR) + "/csg.json", "--voxel-size", "0.1",
                "--half-width", "2.5", "--compression", "none", "--time", "0.5", "--out", vdb }),
    0);
  openvdb::io::File file(vdb);
  file.open(false);
  openvdb::GridBase::Ptr g = file.readGridMetadata("sdf");
  file.close();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->metaValue<std::string>("file_compression"), "active values");
  EXPECT_DOUBLE_EQ(g->metaValue<double>("sdftrace:half_width"), 2.5);
  EXPECT_DOUBLE_EQ(g->metaValue<double>("sdftrace:time"), 0.5);
  const std::string vti = OutputPath("cli_csg.vti");
  EXPECT_EQ(RunCommand(VdbImportCommand, { vdb, "--grid", "sdf", "--out", vti }), 0);
}

TEST(OpenVDBCommands, BadArgumentsFail)
{
  const std::string vdb = OutputPath("cli_bad.vdb");
  const std::string vti = OutputPath("cli_bad.vti");
  std::remove(vdb.c_str());
  std::remove(vti.c_str());
  const std::string scenes = SDFTRACE_SCENES_DIR;
  // Usage errors (exit 2) and failures (exit 1) are both non-zero.
  const std::vector<std::vector<std::string>> bad = {
    { "--out", vdb },                        // no voxel size
    { "--voxel-size", "0.1" },               // no output
    { "--voxel-size", "0", "--out", vdb },   // not positive
    { "--voxel-size", "abc", "--out", vdb }, // not a number
    { "--voxel-size", "0.1", "--half-width", "1", "--out", vdb },
    { "--voxel-size", "0.1", "--compression", "lzma", "--out", vdb },
    { "--voxel-size", "0.1", "--name", "", "--out", vdb },
    { "--voxel-size", "0.1", "--bogus", "--out", vdb },
    { "--voxel-size", "0.1", "--out" }, // incomplete option
    { scenes + "/missing.json", "--voxel-size", "0.1", "--out", vdb },
    { "--voxel-size", "0.1", "--out", "/nonexistent-sdftrace-dir/x.vdb" },
    { "--voxel-size", "1e-7", "--out", vdb },                      // too many voxels
    { "--voxel-size", "1e300", "--out", vdb },                     // voxels beyond the float range
    { "--voxel-size", "0.1", "--out", OutputPath("cli_bad.png") }, // not a .vdb
  };
  for (const auto& args : bad)
  {
    std::string line;
    for (const auto& a : args)
    {
      line += a + " ";
    }
    EXPECT_NE(RunCommand(VdbCommand, args), 0) << line;
  }
  EXPECT_FALSE(FileExists(vdb));

  std::ofstream(OutputPath("cli_garbage.vdb")) << "garbage";
  const std::string good = OutputPath("cli_good.vdb");
  ASSERT_EQ(RunCommand(VdbCommand, { "--voxel-size", "0.5", "--out", good }), 0);
  const std::vector<std::vector<std::string>> badImport = {
    { "--out", vti }, // no input
    { good },         // no output
    { OutputPath("cli_missing.vdb"), "--out", vti },
    { OutputPath("cli_garbage.vdb"), "--out", vti },
    { good, "--grid", "nope", "--out", vti },
    { good, "--out", "/nonexistent-sdftrace-dir/x.vti" },
    { good, "--what", "--out", vti },
    { good, "--out", OutputPath("cli_bad.png") }, // not a .vti
    { good, "--memory-limit", "0.001", "--out", vti },
  };
  for (const auto& args : badImport)
  {
    std::string line;
    for (const auto& a : args)
    {
      line += a + " ";
    }
    EXPECT_NE(RunCommand(VdbImportCommand, args), 0) << line;
  }
  EXPECT_FALSE(FileExists(vti));
  EXPECT_FALSE(FileExists(OutputPath("cli_bad.png")));
}
}
