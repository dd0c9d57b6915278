// vtkSDFOpenVDBReader and vtkSDFGrid: write -> vdb_print -> read back equals the grid;
// choice of grid; every bad input is a VTK error; the grid node's trilinear values,
// exterior bound, Lipschitz constant and GLSL texture.
#include "SDFTestOutput.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFGrid.h"
#include "vtkSDFOpenVDBReader.h"
#include "vtkSDFOpenVDBWriter.h"
#include "vtkSDFSphere.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace
{
using sdftest::ErrorCatcher;
using sdftest::FileExists;
using sdftest::OutputPath;

std::string WriteSphere(const std::string& name, double h, const char* gridName = "sphere")
{
  vtkNew<vtkSDFSphere> sphere;
  sphere->SetCenter(0.1, 0.0, -0.2);
  sphere->SetRadius(1.0);
  vtkNew<vtkSDFOpenVDBWriter> writer;
  writer->SetSDF(sphere);
  writer->SetVoxelSize(h);
  writer->SetGridName(gridName);
  const std::string path = OutputPath(name);
  writer->SetFileName(path.c_str());
  EXPECT_EQ(writer->Write(), 1);
  return path;
}

/** Output of a command (stdout and stderr). */
std::string Capture(const std::string& command)
{
  std::string out;
  if (FILE* p = popen((command + " 2>&1").c_str(), "r"))
  {
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    {
      out.append(buf, n);
    }
    pclose(p);
  }
  return out;
}

class OpenVDBReader : public ::testing::Test
{
protected:
  void SetUp() override { openvdb::initialize(); }
};

//------------------------------------------------------------------------------
TEST_F(OpenVDBReader, RoundTripThroughVdbPrint)
{
  const double h = 2.0 / 128.0;
  const std::string path = WriteSphere("roundtrip.vdb", h);

  openvdb::io::File file(path);
  file.open(false);
  openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(file.readGrid("sphere"));
  file.close();
  ASSERT_TRUE(grid);
  const openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();

#ifdef SDFTRACE_VDB_PRINT
  // An independent reader: OpenVDB's own vdb_print names the grid, its class, type and
  // active voxel count.
  const std::string text = Capture(std::string(SDFTRACE_VDB_PRINT) + " -l -m '" + path + "'");
  std::cout << text;
  EXPECT_NE(text.find("sphere"), std::string::npos) << text;
  EXPECT_NE(text.find("level set"), std::string::npos) << text;
  EXPECT_NE(text.find("float"), std::string::npos) << text;
  EXPECT_NE(text.find(std::to_string(grid->activeVoxelCount())), std::string::npos) << text;
  EXPECT_NE(text.find("sdftrace:scene"), std::string::npos) << text;
#else
  std::cout << "vdb_print not found: skipping the independent check\n";
#endif

  vtkNew<vtkSDFOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  EXPECT_EQ(reader->GetSDF(), nullptr);
  reader->Update();
  EXPECT_STREQ(reader->GetReadGridName(), "sphere");
  EXPECT_FLOAT_EQ(static_cast<float>(reader->GetBackground()), grid->background());
  vtkImageData* image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_EQ(dims[i], box.dim()[i]);
    EXPECT_DOUBLE_EQ(image->GetSpacing()[i], h);
    EXPECT_DOUBLE_EQ(image->GetOrigin()[i], box.min()[i] * h);
  }
  auto* distance = vtkFloatArray::SafeDownCast(image->GetPointData()->GetArray("Distance"));
  ASSERT_TRUE(distance);
  EXPECT_EQ(image->GetPointData()->GetScalars(), distance);
  // Every point equals the grid's value there (active, inactive or tile alike).
  openvdb::FloatGrid::ConstAccessor acc = grid->getConstAccessor();
  size_t differ = 0;
  vtkIdType n = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++n)
      {
        const openvdb::Coord ijk = box.min().offsetBy(i, j, k);
        differ += distance->GetValue(n) != acc.getValue(ijk) ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(differ, 0u);

  vtkFieldData* fd = image->GetFieldData();
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("GridName"));
  ASSERT_TRUE(name);
  EXPECT_EQ(name->GetValue(0), "sphere");
  ASSERT_TRUE(fd->GetArray("LevelSetBackground"));
  EXPECT_FLOAT_EQ(static_cast<float>(fd->GetArray("LevelSetBackground")->GetTuple1(0)),
    static_cast<float>(3 * h));
  ASSERT_TRUE(fd->GetAbstractArray("SDFScene"));

  // The node over the output: its values at the grid points are the voxels'.
  vtkSDFGrid* node = reader->GetSDF();
  ASSERT_TRUE(node);
  node->Update();
  EXPECT_NEAR(node->GetEffectiveBackground(), 3 * h, 1e-9);
  double b[6];
  ASSERT_TRUE(node->ComputeBounds(b));
  EXPECT_NEAR(b[0], box.min()[0] * h, 1e-6);
  EXPECT_NEAR(b[5], box.max()[2] * h, 1e-6);
  for (const openvdb::Coord& ijk :
    { openvdb::Coord(70, 0, -13), openvdb::Coord(-10, 55, 3), openvdb::Coord(0, 0, 0) })
  {
    const glm::vec3 p(ijk[0] * h, ijk[1] * h, ijk[2] * h);
    EXPECT_NEAR(node->Evaluate(p), acc.getValue(ijk), 1e-6) << ijk;
  }
  // Near the surface the trilinear level set is the sphere's distance to O(h^2).
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  double worst = 0.0;
  for (int i = 0; i < 2000; ++i)
  {
    glm::vec3 d(u(rng), u(rng), u(rng));
    if (glm::length(d) < 1e-3f)
    {
      continue;
    }
    d = glm::normalize(d);
    const glm::vec3 p =
      glm::vec3(0.1f, 0.0f, -0.2f) + d * static_cast<float>(1.0 + 2.0 * h * u(rng));
    const double exact = glm::length(p - glm::vec3(0.1f, 0.0f, -0.2f)) - 1.0;
    worst = std::max(worst, std::abs(node->Evaluate(p) - exact));
  }
  EXPECT_LT(worst, 0.05 * h);
  EXPECT_GE(node->GetLipschitz(), 1.0);
  EXPECT_LT(node->GetLipschitz(), 1.1);
  std::cout << "level set node: Lipschitz " << node->GetLipschitz()
            << ", worst error near the surface " << worst / h << " voxels\n";
}

//------------------------------------------------------------------------------
TEST_F(OpenVDBReader, ChoosesTheFirstLevelSetOrTheNamedGrid)
{
  const std::string path = OutputPath("several.vdb");
  {
    openvdb::FloatGrid::Ptr fog = openvdb::FloatGrid::create(0.0f);
    fog->setName("density");
    fog->setGridClass(openvdb::GRID_FOG_VOLUME);
    fog->tree().setValue(openvdb::Coord(1, 2, 3), 0.5f);
    openvdb::FloatGrid::Ptr a =
      openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0.0f), 0.1f);
    a->setName("a");
    openvdb::FloatGrid::Ptr b = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
      0.5f, openvdb::Vec3f(2.0f, 0.0f, 0.0f), 0.05f);
    b->setName("b");
    openvdb::io::File file(path);
    file.write({ fog, a, b });
  }
  vtkNew<vtkSDFOpenVDBReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_STREQ(reader->GetReadGridName(), "a");
  ASSERT_EQ(reader->GetGridNames()->GetNumberOfValues(), 3);
  EXPECT_GE(reader->GetGridNames()->LookupValue("density"), 0);
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], -1.2, 1e-6);

  reader->SetGridName("b");
  reader->Update();
  EXPECT_STREQ(reader->GetReadGridName(), "b");
  reader->GetOutput()->GetBounds(bounds);
  EXPECT_NEAR(bounds[0], 2.0 - 0.5 - 0.1, 1e-6);
  EXPECT_FLOAT_EQ(static_cast<float>(reader->GetOutput()->GetSpacing()[0]), 0.05f);
  ASSERT_TRUE(reader->GetSDF());
  EXPECT_NEAR(reader->GetSDF()->EvaluateFunction(2.5, 0.0, 0.0), 0.0, 1e-6);
  EXPECT_TRUE(vtkSDFOpenVDBReader::CanReadFile(path.c_str()));
  EXPECT_FALSE(vtkSDFOpenVDBReader::CanReadFile(OutputPath("no-such.vdb").c_str()));

  // After an error the reader recovers once given a good name.
  vtkNew<vtkCallbackCommand> quiet;
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  {
    ErrorCatcher e(reader);
    reader->SetGridName("zzz");
    reader->Update();
    EXPECT_TRUE(e.Contains("no grid named 'zzz'")) << e.All();
    EXPECT_EQ(reader->GetSDF(), nullptr);
  }
  reader->SetGridName("a");
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u);
  ASSERT_TRUE(reader->GetSDF());
  EXPECT_NEAR(reader->GetSDF()->EvaluateFunction(1.0, 0.0, 0.0), 0.0, 1e-6);
}

//------------------------------------------------------------------------------
struct BadFile
{
  std::string Name;
  std::string GridName;
  std::string Message;
};

// Names the case in test names (instead of a dump of the struct's bytes).
void PrintTo(const BadFile& c, std::ostream* os)
{
  *os << (c.Name.empty() ? "(no file)" : c.Name) << " " << c.GridName;
}

// Each test runs in its own process and makes the files again: each file is written under
// a name of this process's and renamed, so that a test running beside it never reads a
// half-written file.
template <class Write>
void Publish(const std::string& name, Write write)
{
  const std::string final = OutputPath(name);
  const std::string temporary = final + "." + std::to_string(getpid()) + ".tmp";
  write(temporary);
  ASSERT_EQ(std::rename(temporary.c_str(), final.c_str()), 0) << final;
}

class OpenVDBReaderErrors
  : public OpenVDBReader
  , public ::testing::WithParamInterface<BadFile>
{
public:
  static void MakeFiles()
  {
    openvdb::initialize();
    // Not a .vdb at all, and a real one cut in half.
    Publish("garbage.vdb",
      [](const std::string& path)
      { std::ofstream(path) << "this is not an OpenVDB file, not even close"; });
    const std::string good = WriteSphere("tocut." + std::to_string(getpid()) + ".vdb", 0.05);
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::remove(good.c_str());
    Publish("truncated.vdb",
      [&](const std::string& path)
      {
        std::ofstream(path, std::ios::binary)
          .write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
      });
    Publish("empty.vdb", [](const std::string& path) { std::ofstream(path, std::ios::binary); });
    // Cut inside the file's metadata and grid descriptors, where OpenVDB reads strings of
    // garbage lengths unless the stream stops it.
    for (size_t cut : { 8, 60, 100, 300 })
    {
      Publish("cut" + std::to_string(cut) + ".vdb",
        [&](const std::string& path) {
          std::ofstream(path, std::ios::binary)
            .write(bytes.data(), static_cast<std::streamsize>(cut));
        });
    }

    openvdb::FloatGrid::Ptr fog = openvdb::FloatGrid::create(0.0f);
    fog->setName("density");
    fog->setGridClass(openvdb::GRID_FOG_VOLUME);
    fog->tree().setValue(openvdb::Coord(1, 2, 3), 0.5f);
    openvdb::Vec3SGrid::Ptr vec = openvdb::Vec3SGrid::create();
    vec->setName("velocity");
    vec->setGridClass(openvdb::GRID_LEVEL_SET);
    vec->tree().setValue(openvdb::Coord(0), openvdb::Vec3s(1.0f));
    openvdb::FloatGrid::Ptr none = openvdb::createLevelSet<openvdb::FloatGrid>(0.1, 3.0);
    none->setName("nothing");
    openvdb::FloatGrid::Ptr turned =
      openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0.0f), 0.1f);
    turned->setName("rotated");
    turned->transform().postRotate(0.3, openvdb::math::Y_AXIS);
    Publish("odd.vdb",
      [&](const std::string& path) {
        openvdb::io::File(path).write({ fog, vec, none, turned });
      });
    Publish(
      "nolevelset.vdb", [&](const std::string& path) { openvdb::io::File(path).write({ fog }); });
  }
};

TEST_P(OpenVDBReaderErrors, IsAClearError)
{
  static bool made = false;
  if (!made)
  {
    MakeFiles();
    made = true;
  }
  const BadFile& c = GetParam();
  vtkNew<vtkSDFOpenVDBReader> reader;
  // The executive's "returned failure" note would only repeat the reader's error.
  vtkNew<vtkCallbackCommand> quiet;
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  ErrorCatcher e(reader);
  if (!c.Name.empty())
  {
    reader->SetFileName(OutputPath(c.Name).c_str());
  }
  reader->SetGridName(c.GridName.c_str());
  const auto start = std::chrono::steady_clock::now();
  reader->Update();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_TRUE(e.Contains(c.Message)) << e.All();
  EXPECT_LT(e.All().size(), 1000u) << "an excerpt, not the file's garbage";
  EXPECT_NE(reader->GetErrorCode(), 0u);
  EXPECT_EQ(reader->GetSDF(), nullptr);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  std::cout << e.All();
}

INSTANTIATE_TEST_SUITE_P(BadInputs, OpenVDBReaderErrors,
  ::testing::Values(BadFile{ "", "", "No file name" }, BadFile{ "missing.vdb", "", "Cannot read" },
    BadFile{ "garbage.vdb", "", "Cannot read" }, BadFile{ "truncated.vdb", "", "Cannot read" },
    BadFile{ "empty.vdb", "", "Cannot read" }, BadFile{ "cut8.vdb", "", "truncated" },
    BadFile{ "cut60.vdb", "", "truncated" }, BadFile{ "cut100.vdb", "", "truncated" },
    BadFile{ "cut300.vdb", "", "truncated" },
    BadFile{ "nolevelset.vdb", "", "holds no level-set grid (grids: density)" },
    BadFile{ "odd.vdb", "missing", "has no grid named 'missing'" },
    BadFile{ "odd.vdb", "density", "is of class fog volume, not a level set" },
    BadFile{ "odd.vdb", "velocity", "not a float level set" },
    BadFile{ "odd.vdb", "nothing", "has no active voxels" },
    BadFile{ "odd.vdb", "rotated", "rotated" }),
  [](const ::testing::TestParamInfo<BadFile>& info)
  {
    std::string n = info.param.Name.empty() ? std::string("noname") : info.param.Name;
    n = n.substr(0, n.find('.')) + info.param.GridName;
    return n;
  });

//------------------------------------------------------------------------------
// vtkSDFGrid on its own.

vtkSmartPointer<vtkImageData> LinearImage(double gx, double gy, double gz, double c)
{
  auto im = vtkSmartPointer<vtkImageData>::New();
  im->SetDimensions(9, 7, 5);
  im->SetOrigin(-1.0, 0.5, 2.0);
  im->SetSpacing(0.25, 0.5, 0.3);
  vtkNew<vtkDoubleArray> v;
  v->SetName("f");
  v->SetNumberOfTuples(im->GetNumberOfPoints());
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    double x[3];
    im->GetPoint(i, x);
    v->SetValue(i, gx * x[0] + gy * x[1] + gz * x[2] + c);
  }
  im->GetPointData()->SetScalars(v);
  return im;
}

TEST(SDFGrid, TrilinearIsExactForLinearData)
{
  auto im = LinearImage(0.3, -0.2, 0.5, 0.1);
  vtkNew<vtkSDFGrid> grid;
  grid->SetImage(im);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(-1.0, 1.0), uy(0.5, 3.5), uz(2.0, 3.2);
  for (int i = 0; i < 500; ++i)
  {
    const double x = ux(rng), y = uy(rng), z = uz(rng);
    ASSERT_NEAR(grid->EvaluateFunction(x, y, z), 0.3 * x - 0.2 * y + 0.5 * z + 0.1, 1e-5);
  }
  // Grid points, the far corner included.
  EXPECT_NEAR(grid->EvaluateFunction(1.0, 3.5, 3.2), 0.3 - 0.7 + 1.6 + 0.1, 1e-6);
  double b[6];
  ASSERT_TRUE(grid->ComputeBounds(b));
  EXPECT_DOUBLE_EQ(b[1], 1.0);
  EXPECT_NEAR(b[5], 3.2, 1e-6);
  // |gradient| = 0.62 < 1: the constant is 1.
  EXPECT_DOUBLE_EQ(grid->GetLipschitz(), 1.0);
  // A double array is converted: the texture is a float copy.
  EXPECT_EQ(grid->GetTextureImage()->GetScalarType(), VTK_FLOAT);

  // A steeper field: the measured constant is its gradient, exactly for linear data.
  grid->SetImage(LinearImage(2.0, 0.0, 0.0, 5.0));
  EXPECT_NEAR(grid->GetLipschitz(), 2.0, 1e-5);
  // Negative values on the box boundary: outside, g + a adds an orthogonal unit slope.
  grid->SetImage(LinearImage(2.0, 0.0, 0.0, 0.0));
  EXPECT_NEAR(grid->GetLipschitz(), std::sqrt(5.0), 1e-5);
  grid->SetImage(LinearImage(1.2, -1.6, 0.0, 10.0)); // positive everywhere
  EXPECT_NEAR(grid->GetLipschitz(), 2.0, 1e-5);
}

TEST(SDFGrid, OutsideTheBoxIsADistanceBound)
{
  // The sampled unit sphere; outside its box the node never exceeds the true distance
  // (plus the interpolation error) and is at least the distance to the box.
  auto im = vtkSmartPointer<vtkImageData>::New();
  const int n = 41;
  const double h = 2.4 / (n - 1);
  im->SetDimensions(n, n, n);
  im->SetOrigin(-1.2, -1.2, -1.2);
  im->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> v;
  v->SetNumberOfTuples(im->GetNumberOfPoints());
  for (vtkIdType i = 0; i < im->GetNumberOfPoints(); ++i)
  {
    double x[3];
    im->GetPoint(i, x);
    v->SetValue(i, static_cast<float>(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0));
  }
  im->GetPointData()->SetScalars(v);
  vtkNew<vtkSDFGrid> grid;
  grid->SetImage(im);
  grid->Update();
  // Unclamped float data: the texture is the input array itself.
  EXPECT_EQ(grid->GetTextureImage()->GetPointData()->GetScalars(), v.Get());
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  int outside = 0;
  for (int i = 0; i < 3000; ++i)
  {
    const double x[3] = { u(rng), u(rng), u(rng) };
    double q[3];
    double a2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      q[c] = std::min(std::max(x[c], -1.2), 1.2);
      a2 += (x[c] - q[c]) * (x[c] - q[c]);
    }
    if (a2 == 0.0)
    {
      continue;
    }
    ++outside;
    const double d = grid->EvaluateFunction(const_cast<double*>(x));
    const double exact = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - 1.0;
    ASSERT_LE(d, exact + 0.01 * h);
    ASSERT_GE(d, std::sqrt(a2) - 1e-6);
  }
  EXPECT_GT(outside, 2000);

  // Clamping to a band.
  grid->SetBackground(0.1);
  EXPECT_NEAR(grid->EvaluateFunction(0.0, 0.0, 0.0), -0.1, 1e-7);
  EXPECT_NEAR(grid->EvaluateFunction(1.05, 0.0, 0.0), 0.05, 1e-3);
  EXPECT_NE(grid->GetTextureImage()->GetPointData()->GetScalars(), v.Get());
  EXPECT_NEAR(grid->GetTextureImage()->GetPointData()->GetScalars()->GetRange()[1], 0.1, 1e-7);
}

TEST(SDFGrid, EmitsATexturedFunction)
{
  auto im = LinearImage(1.0, 0.0, 0.0, -0.25);
  vtkNew<vtkSDFGrid> a;
  a->SetImage(im);
  vtkNew<vtkSDFGrid> b;
  b->SetImage(LinearImage(0.0, 1.0, 0.0, -2.0));
  vtkNew<vtkSDFBoolean> u;
  u->AddChild(a);
  u->AddChild(b);
  u->AddChild(a); // the same grid twice shares one texture
  vtkNew<vtkSDFGLSLWriter> w;
  ASSERT_TRUE(w->AddScene(u, "sdfMap"));
  EXPECT_EQ(w->GetNumberOfTextures(), 2);
  EXPECT_EQ(w->GetTexture(0), a->GetTextureImage());
  EXPECT_EQ(w->GetTexture(1), b->GetTextureImage());
  EXPECT_EQ(w->GetTexture(2), nullptr);
  const std::string src = w->GetSource();
  EXPECT_NE(src.find("uniform sampler3D sdfTex0;"), std::string::npos);
  EXPECT_NE(src.find("uniform sampler3D sdfTex1;"), std::string::npos);
  EXPECT_NE(src.find("textureLod(sdfTex1, "), std::string::npos) << src;
  EXPECT_LT(src.find("uniform sampler3D sdfTex1;"), src.find("textureLod(sdfTex0"));
  EXPECT_EQ(vtkSDFGLSLWriter::GetTextureName(3), "sdfTex3");
  std::vector<float> values;
  w->CollectUniformValues(values);
  EXPECT_NE(std::find(values.begin(), values.end(), -1.0f), values.end()); // a's box
  w->Reset();
  EXPECT_EQ(w->GetNumberOfTextures(), 0);
}

TEST(SDFGrid, BadImagesAreErrors)
{
  vtkNew<vtkSDFGrid> grid;
  {
    ErrorCatcher e(grid);
    grid->Update();
    EXPECT_TRUE(e.Contains("no image")) << e.All();
    double b[6];
    EXPECT_FALSE(grid->ComputeBounds(b));
    EXPECT_GT(grid->EvaluateFunction(0.0, 0.0, 0.0), 1e20);
  }
  auto flat = LinearImage(1, 0, 0, 0);
  flat->SetDimensions(9, 7, 1);
  flat->GetPointData()->GetScalars()->SetNumberOfTuples(63);
  {
    ErrorCatcher e(grid);
    grid->SetImage(flat);
    grid->Update();
    EXPECT_TRUE(e.Contains("at least 2 points")) << e.All();
  }
  {
    ErrorCatcher e(grid);
    grid->SetImage(LinearImage(1, 0, 0, 0));
    grid->SetArrayName("nope");
    grid->Update();
    EXPECT_TRUE(e.Contains("no point array 'nope'")) << e.All();
  }
  {
    ErrorCatcher e(grid);
    grid->SetArrayName("f");
    grid->Update();
    EXPECT_TRUE(e.All().empty()) << e.All();
  }
}
}

namespace
{
//------------------------------------------------------------------------------
// The dense image must fit: MemoryLimit (or the available memory) is checked before any
// allocation, and the reader recovers when the limit is raised.
TEST_F(OpenVDBReader, ImageLargerThanTheMemoryLimitIsRefused)
{
  const std::string path = WriteSphere("memorylimit.vdb", 0.05);
  vtkNew<vtkSDFOpenVDBReader> reader;
  vtkNew<vtkCallbackCommand> quiet;
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->SetFileName(path.c_str());
  reader->SetMemoryLimit(0.01);
  {
    ErrorCatcher e(reader);
    reader->Update();
    EXPECT_TRUE(e.Contains("more than the memory limit of 0.01 MiB")) << e.All();
    EXPECT_TRUE(e.Contains("voxels")) << e.All();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  }
  reader->SetMemoryLimit(0.0);
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0u);
  EXPECT_GT(reader->GetOutput()->GetNumberOfPoints(), 1000);
}
}
