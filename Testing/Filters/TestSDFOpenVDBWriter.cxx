// vtkSDFOpenVDBWriter: the level set of a sphere against OpenVDB's own
// tools::createLevelSetSphere, voxel for voxel; file metadata and compression; atomic
// writes (also on a full disk, as a file-size limit), the output string, and every bad
// input.
#include "SDFTestOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFOpenVDBWriter.h"
#include "vtkSDFPlane.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTwist.h"
#include "vtkSmartPointer.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <dirent.h>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/resource.h>
#include <sys/stat.h>
#include <vector>

namespace
{
using sdftest::ErrorCatcher;
using sdftest::FileExists;
using sdftest::OutputPath;

long FileSize(const std::string& path)
{
  struct stat st;
  return stat(path.c_str(), &st) == 0 ? static_cast<long>(st.st_size) : -1;
}

/** Names in the test output folder that start with prefix (leftover temporaries). */
std::vector<std::string> FilesStartingWith(const std::string& prefix)
{
  std::vector<std::string> names;
  if (DIR* d = opendir(SDFTRACE_TEST_OUTPUT_DIR))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n.compare(0, prefix.size(), prefix) == 0)
      {
        names.push_back(n);
      }
    }
    closedir(d);
  }
  return names;
}

vtkSmartPointer<vtkSDFSphere> UnitSphere()
{
  auto s = vtkSmartPointer<vtkSDFSphere>::New();
  s->SetCenter(0, 0, 0);
  s->SetRadius(1.0);
  return s;
}

/** A writer of sdf with voxel size h to path. */
vtkSmartPointer<vtkSDFOpenVDBWriter> WriterOf(vtkSDFNode* sdf, double h, const std::string& path)
{
  auto writer = vtkSmartPointer<vtkSDFOpenVDBWriter>::New();
  writer->SetSDF(sdf);
  writer->SetVoxelSize(h);
  writer->SetFileName(path.c_str());
  return writer;
}

// A writer of the unit sphere at voxel size h that has written `name` once; size is the
// file's size.
vtkSmartPointer<vtkSDFOpenVDBWriter> SphereWritten(const std::string& name, double h, long& size)
{
  const std::string path = OutputPath(name);
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = WriterOf(UnitSphere(), h, path);
  size = writer->Write() == 1 ? FileSize(path) : -1;
  return writer;
}

openvdb::FloatGrid::Ptr ReadFloatGrid(const std::string& path, const std::string& name)
{
  openvdb::io::File file(path);
  file.open(false);
  openvdb::GridBase::Ptr base = file.readGrid(name);
  file.close();
  return openvdb::gridPtrCast<openvdb::FloatGrid>(base);
}

class OpenVDBWriter : public ::testing::Test
{
protected:
  void SetUp() override { openvdb::initialize(); }
};

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, SphereMatchesCreateLevelSetSphere)
{
  const float h = 2.0f / 256.0f;
  const float halfWidth = 3.0f;
  const std::string path = OutputPath("sphere_256.vdb");
  auto sphere = UnitSphere();
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sphere);
  writer->SetVoxelSize(h);
  writer->SetHalfWidth(halfWidth);
  writer->SetGridName("sphere");
  writer->SetFileName(path.c_str());
  // Wall and process CPU time (all threads): the machine may be shared, CPU time is the
  // steadier measure of work.
  const auto tw = std::chrono::steady_clock::now();
  const std::clock_t cw = std::clock();
  ASSERT_EQ(writer->Write(), 1);
  const double writeCPU = double(std::clock() - cw) / CLOCKS_PER_SEC;
  std::cout << "Write() "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - tw).count()
            << " s wall including the file\n";

  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  openvdb::FloatGrid::Ptr ref = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
    1.0f, openvdb::Vec3f(0.0f), h, halfWidth);
  const double refCPU = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double refSeconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "writer build " << writer->GetBuildTime() << " s wall (" << writer->GetLeafCount()
            << " leaves, " << writer->GetSkippedLeafCount() << " skipped unsampled), Write() CPU "
            << writeCPU << " s; createLevelSetSphere " << refSeconds << " s wall, CPU " << refCPU
            << " s\n";

  openvdb::FloatGrid::Ptr ours = ReadFloatGrid(path, "sphere");
  ASSERT_TRUE(ours);
  EXPECT_EQ(ref->activeVoxelCount(), 1234086u);
  EXPECT_EQ(ours->activeVoxelCount(), ref->activeVoxelCount());
  EXPECT_EQ(static_cast<openvdb::Index64>(writer->GetActiveVoxelCount()), ours->activeVoxelCount());
  EXPECT_EQ(ours->getGridClass(), openvdb::GRID_LEVEL_SET);
  EXPECT_FLOAT_EQ(ours->background(), halfWidth * h);
  EXPECT_FLOAT_EQ(ours->background(), ref->background());
  EXPECT_TRUE(ours->transform() == ref->transform());
  EXPECT_DOUBLE_EQ(ours->voxelSize()[0], h);
  // Voxel (i, j, k) is centred at world (i, j, k) * h.
  const openvdb::Vec3d w = ours->transform().indexToWorld(openvdb::Coord(10, -3, 7));
  EXPECT_DOUBLE_EQ(w[0], 10.0 * h);
  EXPECT_DOUBLE_EQ(w[1], -3.0 * h);
  EXPECT_DOUBLE_EQ(w[2], 7.0 * h);

  // Every active voxel of the reference is active in ours with the same value; with
  // equal counts the active sets are then equal.
  openvdb::FloatGrid::ConstAccessor acc = ours->getConstAccessor();
  size_t missing = 0;
  size_t differ = 0;
  double maxDiff = 0.0;
  for (auto it = ref->cbeginValueOn(); it; ++it)
  {
    const openvdb::Coord ijk = it.getCoord();
    float v = 0.0f;
    if (!acc.probeValue(ijk, v))
    {
      ++missing;
      continue;
    }
    const double d = std::abs(static_cast<double>(v) - static_cast<double>(*it));
    maxDiff = std::max(maxDiff, d);
    differ += d > 1e-6 * h ? 1 : 0;
  }
  EXPECT_EQ(missing, 0u);
  EXPECT_EQ(differ, 0u) << "largest difference " << maxDiff;
  std::cout << "largest difference of an active value from createLevelSetSphere's: " << maxDiff
            << "\n";
  // Inactive values carry the sign: inside the sphere -background, outside +background.
  EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(0, 0, 0)), -halfWidth * h);
  EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(0, 60, 0)), -halfWidth * h);
  EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(200, 0, 0)), halfWidth * h);
  EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(100, 100, 100)), halfWidth * h);
  // Most leaves are ruled out from their centre alone.
  EXPECT_GT(writer->GetSkippedLeafCount(), 4 * writer->GetLeafCount());
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, MetadataNameAndCompression)
{
  auto sphere = UnitSphere();
  sphere->SetCenter(0.25, -0.5, 0.15);
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sphere);
  writer->SetVoxelSize(0.05);
  writer->SetHalfWidth(4.0);
  writer->SetGridName("ball");
  // OpenVDB never zips level sets (Archive::setGridCompression drops COMPRESS_ZIP for
  // them), so zip and none both store the active mask only.
  const char* expected[3] = { "active values", "active values", "blosc + active values" };
  for (int mode = vtkSDFOpenVDBWriter::NONE; mode <= vtkSDFOpenVDBWriter::BLOSC; ++mode)
  {
    if (mode == vtkSDFOpenVDBWriter::BLOSC && !vtkSDFOpenVDBWriter::IsBloscAvailable())
    {
      continue;
    }
    const std::string path = OutputPath("ball_" + std::to_string(mode) + ".vdb");
    writer->SetCompression(mode);
    writer->SetFileName(path.c_str());
    ASSERT_EQ(writer->Write(), 1) << "compression " << mode;
    openvdb::FloatGrid::Ptr g = ReadFloatGrid(path, "ball");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->metaValue<std::string>("file_compression"), expected[mode]);
    EXPECT_EQ(g->getName(), "ball");
    EXPECT_EQ(g->getGridClass(), openvdb::GRID_LEVEL_SET);
    EXPECT_FLOAT_EQ(g->background(), 0.2f);
    EXPECT_DOUBLE_EQ(g->metaValue<double>("sdftrace:lipschitz"), 1.0);
    EXPECT_DOUBLE_EQ(g->metaValue<double>("sdftrace:half_width"), 4.0);
    const std::string json = g->metaValue<std::string>("sdftrace:scene");
    std::string error;
    vtkSmartPointer<vtkSDFNode> back;
    back.TakeReference(vtkSDFSceneIO::ReadNode(json, error));
    ASSERT_TRUE(back) << error;
    EXPECT_STREQ(back->GetNodeType(), "sphere");
    EXPECT_DOUBLE_EQ(back->GetParameter("center", 1), -0.5);
    // Values are the SDF's, within the band of 4 voxels.
    openvdb::FloatGrid::ConstAccessor acc = g->getConstAccessor();
    const openvdb::Coord surface(25, -10, 3); // (1.25, -0.5, 0.15)
    float v = 0.0f;
    EXPECT_TRUE(acc.probeValue(surface, v));
    EXPECT_NEAR(v, 0.0f, 1e-6f);
    for (int k = -3; k <= 3; ++k)
    {
      EXPECT_TRUE(acc.isValueOn(surface.offsetBy(k, 0, 0)));
      EXPECT_NEAR(acc.getValue(surface.offsetBy(k, 0, 0)), 0.05f * k, 1e-6f);
    }
    EXPECT_FALSE(acc.isValueOn(surface.offsetBy(4, 0, 0)));
  }
  EXPECT_TRUE(FilesStartingWith("ball_0.tmp").empty());
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, BoundsOfTwistedScene)
{
  // A bound (the twist divides by a constant of its own above 1): the skip rule divides by
  // the tree's L, so no part of the band is lost; compare with a dense scan of the same voxels.
  auto box = vtkSmartPointer<vtkSDFRoundedBox>::New();
  box->SetSize(0.3, 1.0, 0.3);
  box->SetRadius(0.05);
  auto twist = vtkSmartPointer<vtkSDFTwist>::New();
  twist->AddChild(box);
  twist->SetRate(1.5);
  ASSERT_GT(twist->GetLocalLipschitz(), 1.0);
  const double h = 0.04;
  const std::string path = OutputPath("twist.vdb");
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = WriterOf(twist, h, path);
  ASSERT_EQ(writer->Write(), 1);
  openvdb::FloatGrid::Ptr g = ReadFloatGrid(path, "sdf");
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->metaValue<double>("sdftrace:lipschitz"), twist->GetLipschitz());
  openvdb::FloatGrid::ConstAccessor acc = g->getConstAccessor();
  const float bg = static_cast<float>(3 * h);
  size_t expected = 0;
  size_t wrong = 0;
  for (int k = -30; k <= 30; ++k)
  {
    for (int j = -40; j <= 40; ++j)
    {
      for (int i = -30; i <= 30; ++i)
      {
        const float d = twist->Evaluate(glm::vec3(i * h, j * h, k * h));
        const bool on = std::abs(d) < bg;
        expected += on ? 1 : 0;
        float v = 0.0f;
        const bool active = acc.probeValue(openvdb::Coord(i, j, k), v);
        wrong += (active != on || (on && v != d) || (!on && v != (d > 0 ? bg : -bg))) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(g->activeVoxelCount(), expected);
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, UnboundedSDFNeedsARegion)
{
  vtkNew<vtkSDFPlane> plane;
  plane->SetNormal(0, 1, 0);
  plane->SetOffset(0.2);
  const std::string path = OutputPath("plane.vdb");
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = WriterOf(plane, 0.1, path);
  {
    ErrorCatcher e(writer);
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_TRUE(e.Contains("unbounded")) << e.All();
  }
  writer->SetRegion(-1, 1, -1, 1, -1, 1);
  ASSERT_EQ(writer->Write(), 1);
  openvdb::FloatGrid::Ptr g = ReadFloatGrid(path, "sdf");
  ASSERT_TRUE(g);
  openvdb::FloatGrid::ConstAccessor acc = g->getConstAccessor();
  EXPECT_NEAR(acc.getValue(openvdb::Coord(0, 2, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(acc.getValue(openvdb::Coord(5, 3, -5)), 0.1f, 1e-6f);
  EXPECT_FLOAT_EQ(acc.getValue(openvdb::Coord(0, -8, 0)), -0.3f);
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, BadInputsAreErrors)
{
  auto sphere = UnitSphere();
  const std::string path = OutputPath("bad.vdb");
  std::remove(path.c_str());
  vtkNew<vtkSDFOpenVDBWriter> writer;
  ErrorCatcher e(writer);

  writer->SetFileName(path.c_str());
  writer->SetVoxelSize(0.1);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("No SDF")) << e.All();

  writer->SetSDF(sphere);
  writer->SetFileName(nullptr);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("file name")) << e.All();

  writer->SetFileName(path.c_str());
  for (double h : { 0.0, -1.0, std::nan("") })
  {
    writer->SetVoxelSize(h);
    EXPECT_EQ(writer->Write(), 0);
  }
  EXPECT_TRUE(e.Contains("voxel size must be a positive number")) << e.All();
  writer->SetVoxelSize(0.1);

  writer->SetHalfWidth(1.0);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("half width")) << e.All();
  writer->SetHalfWidth(3.0);

  writer->SetGridName("");
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("grid name")) << e.All();
  writer->SetGridName("sdf");

  writer->SetVoxelSize(1e-6);
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("MaximumCandidateLeaves")) << e.All();
  writer->SetVoxelSize(0.1);

  writer->SetRegion(5, 6, 5, 6, 5, 6); // does not meet the sphere's bounds
  EXPECT_EQ(writer->Write(), 0);
  EXPECT_TRUE(e.Contains("empty")) << e.All();
  writer->SetRegion(0, -1, 0, -1, 0, -1);

  if (!vtkSDFOpenVDBWriter::IsBloscAvailable())
  {
    writer->SetCompressionToBlosc();
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_TRUE(e.Contains("Blosc")) << e.All();
    writer->SetCompressionToZip();
  }
  EXPECT_FALSE(FileExists(path));

  // Unwritable paths (as root, permissions do not stop us: use paths that cannot be).
  for (const std::string bad : { std::string("/nonexistent-sdftrace-dir/x.vdb"),
         OutputPath("bad.vdb/inside.vdb"), std::string(SDFTRACE_TEST_OUTPUT_DIR) })
  {
    e.Clear();
    if (bad.find("bad.vdb/") != std::string::npos)
    {
      std::ofstream(path) << "a file, not a directory";
    }
    writer->SetFileName(bad.c_str());
    EXPECT_EQ(writer->Write(), 0) << bad;
    EXPECT_TRUE(e.Contains("Cannot write " + bad)) << e.All();
  }
  std::remove(path.c_str());
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBWriter, FailedWriteKeepsThePreviousFile)
{
  const std::string path = OutputPath("keep.vdb");
  long size = 0;
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = SphereWritten("keep.vdb", 0.1, size);
  ASSERT_GT(size, 0);
  // A failure before writing and a failure of the rename (the target is a directory)
  // both leave the old file and no temporary.
  {
    ErrorCatcher e(writer);
    writer->SetHalfWidth(0.5);
    EXPECT_EQ(writer->Write(), 0);
  }
  EXPECT_EQ(FileSize(path), size);
  writer->SetHalfWidth(3.0);
  const std::string dir = OutputPath("keepdir.vdb");
  mkdir(dir.c_str(), 0755);
  {
    ErrorCatcher e(writer);
    writer->SetFileName(dir.c_str());
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_TRUE(e.Contains("Cannot write")) << e.All();
  }
  rmdir(dir.c_str());
  EXPECT_TRUE(FilesStartingWith("keepdir.tmp").empty());
  EXPECT_TRUE(ReadFloatGrid(path, "sdf"));
}
}

namespace
{
using sdftest::FileSizeLimit;

TEST_F(OpenVDBWriter, FullDiskIsAnErrorAndKeepsThePreviousFile)
{
  const std::string path = OutputPath("full.vdb");
  long size = 0;
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = SphereWritten("full.vdb", 0.02, size);
  ASSERT_GT(size, 64 * 1024);
  std::ofstream(path, std::ios::trunc) << "old";
  {
    ErrorCatcher e(writer);
    FileSizeLimit limit(64 * 1024);
    EXPECT_EQ(writer->Write(), 0);
    EXPECT_TRUE(e.Contains("Cannot write " + path + ": File too large")) << e.All();
  }
  EXPECT_EQ(FileSize(path), 3);
  EXPECT_TRUE(FilesStartingWith("full.tmp").empty());
}

TEST_F(OpenVDBWriter, OutputStringHoldsTheFile)
{
  const std::string path = OutputPath("string.vdb");
  auto sphere = UnitSphere();
  vtkSmartPointer<vtkSDFOpenVDBWriter> writer = WriterOf(sphere, 0.1, path);
  ASSERT_EQ(writer->Write(), 1);
  std::ifstream f(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  writer->SetFileName(nullptr);
  writer->WriteToOutputStringOn();
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_FALSE(FileExists(path));
  // The same bytes but the archive's unique tag (36 characters after the header).
  const std::string& bytes = writer->GetOutputString();
  ASSERT_EQ(bytes.size(), file.size());
  EXPECT_EQ(bytes.substr(0, 21), file.substr(0, 21));
  EXPECT_EQ(bytes.substr(21 + 36), file.substr(21 + 36));
}

TEST_F(OpenVDBWriter, SDFFromTheInputWritesWhatSetSDFWrites)
{
  // A vtkWriter: the SDF an input carries (here at time 0.5, a sphere whose radius grows
  // with t) gives the file SetSDF() gives at that time; SetSDF() takes precedence.
  auto sphere = UnitSphere();
  sphere->SetParameterExpression("radius", 0, "1 + t");
  vtkNew<vtkPolyData> carrier;
  std::string error;
  ASSERT_TRUE(vtkSDFFieldData::MakeProxy(sphere, 0.5, nullptr, 0, 1, carrier, error)) << error;
  auto bytesOf = [](vtkSDFOpenVDBWriter* w)
  {
    w->SetVoxelSize(0.1);
    w->WriteToOutputStringOn();
    EXPECT_EQ(w->Write(), 1);
    const std::string& b = w->GetOutputString();
    return b.size() > 57 ? b.substr(0, 21) + b.substr(21 + 36) : std::string();
  };
  vtkNew<vtkSDFOpenVDBWriter> fromInput;
  fromInput->SetInputData(carrier);
  const std::string a = bytesOf(fromInput);
  vtkNew<vtkSDFOpenVDBWriter> fromNode;
  fromNode->SetSDF(UnitSphere());
  fromNode->GetSDF()->SetParameterExpression("radius", 0, "1 + t");
  fromNode->SetTime(0.5);
  const std::string b = bytesOf(fromNode);
  ASSERT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  // A node set beside the input wins: the unit sphere at time 0, a smaller grid.
  fromInput->SetSDF(UnitSphere());
  const std::string c = bytesOf(fromInput);
  EXPECT_NE(c, a);
  EXPECT_LT(fromInput->GetActiveVoxelCount(), fromNode->GetActiveVoxelCount());
  // An input without an SDF is an error naming it.
  fromInput->SetSDF(nullptr);
  fromInput->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  ErrorCatcher e(fromInput);
  fromInput->WriteToOutputStringOn();
  EXPECT_EQ(fromInput->Write(), 0);
  EXPECT_TRUE(e.Contains("No SDF to write: the input carries no SDF")) << e.All();
}

TEST_F(OpenVDBWriter, VoxelSizeBeyondTheFloatRangeIsRefused)
{
  const std::string path = OutputPath("huge_voxels.vdb");
  auto sphere = UnitSphere();
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sphere);
  writer->SetFileName(path.c_str());
  for (double h : { 1e300, 1e38 })
  {
    ErrorCatcher e(writer);
    writer->SetVoxelSize(h);
    EXPECT_EQ(writer->Write(), 0) << h;
    EXPECT_TRUE(e.Contains("float range")) << e.All();
  }
  EXPECT_FALSE(FileExists(path));
}
}
