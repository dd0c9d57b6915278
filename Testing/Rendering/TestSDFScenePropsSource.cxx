// vtkSDFScenePropsSource: a scene's props as a multiblock of meshes, with the colours and
// opacities the importer gives their actors; file props relative to the scene file; a
// bad prop an error with an empty output.
#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSDFScenePropsSource.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkXMLPolyDataWriter.h"

#include "SDFTestOutput.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace
{
namespace fs = std::filesystem;

vtkPolyData* Block(vtkMultiBlockDataSet* props, int i)
{
  return vtkPolyData::SafeDownCast(props->GetBlock(i));
}

double Field(vtkPolyData* mesh, const char* name, int component)
{
  auto array = vtkDoubleArray::SafeDownCast(mesh->GetFieldData()->GetArray(name));
  return array ? array->GetComponent(0, component) : -1.0;
}
}

TEST(SDFScenePropsSource, DefaultSceneHasTheGroundAndTheBall)
{
  vtkNew<vtkSDFScenePropsSource> source;
  source->Update();
  ASSERT_STREQ(source->GetLastError(), "");
  vtkMultiBlockDataSet* props = source->GetOutput();
  ASSERT_EQ(props->GetNumberOfBlocks(), 2u);
  EXPECT_STREQ(props->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME()), "plane 0");
  EXPECT_STREQ(props->GetMetaData(1u)->Get(vtkCompositeDataSet::NAME()), "sphere 1");
  // Examples/scenes/default.json: a ball of radius 2.5 at (7.6, 0, 0), colour (0.85, 0.3, 0.7).
  vtkPolyData* ball = Block(props, 1);
  ASSERT_NE(ball, nullptr);
  double b[6];
  ball->GetBounds(b);
  // A tessellated sphere (resolution 48) lies within 0.01 of the true one.
  EXPECT_NEAR(b[0], 5.1, 1e-2);
  EXPECT_NEAR(b[1], 10.1, 1e-2);
  EXPECT_NEAR(b[3], 2.5, 1e-2);
  EXPECT_DOUBLE_EQ(Field(ball, "PropColor", 0), 0.85);
  EXPECT_DOUBLE_EQ(Field(ball, "PropColor", 2), 0.7);
  EXPECT_DOUBLE_EQ(Field(ball, "PropOpacity", 0), 1.0);
  auto type = vtkStringArray::SafeDownCast(ball->GetFieldData()->GetAbstractArray("PropType"));
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->GetValue(0), "sphere");
  auto rgba = vtkUnsignedCharArray::SafeDownCast(ball->GetPointData()->GetScalars());
  ASSERT_NE(rgba, nullptr);
  EXPECT_EQ(rgba->GetNumberOfTuples(), ball->GetNumberOfPoints());
  EXPECT_EQ(rgba->GetValue(0), 217); // 0.85 * 255
  EXPECT_EQ(rgba->GetValue(3), 255);
  // The ground: a plane at y = -20.5, 80 x 80.
  Block(props, 0)->GetBounds(b);
  EXPECT_NEAR(b[2], -20.5, 1e-9);
  EXPECT_NEAR(b[1] - b[0], 80.0, 1e-9);
}

TEST(SDFScenePropsSource, FilePropsAreRelativeToTheScene)
{
  const fs::path dir = sdftest::FreshOutputDirectory("props-source");
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(0.0, 3.0, 0.0);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(sphere->GetOutputPort());
  writer->SetFileName((dir / "mesh.vtp").string().c_str());
  ASSERT_EQ(writer->Write(), 1);
  std::ofstream((dir / "scene.json").string())
    << R"({"sdf": {"type": "sphere"}, "props": [{"type": "file", "path": "mesh.vtp",)"
    << R"( "color": [0.2, 0.4, 0.6], "opacity": 0.5}]})";
  vtkNew<vtkSDFScenePropsSource> source;
  source->SetFileName((dir / "scene.json").string().c_str());
  source->Update();
  ASSERT_STREQ(source->GetLastError(), "");
  ASSERT_EQ(source->GetOutput()->GetNumberOfBlocks(), 1u);
  vtkPolyData* mesh = Block(source->GetOutput(), 0);
  EXPECT_EQ(mesh->GetNumberOfPoints(), sphere->GetOutput()->GetNumberOfPoints());
  EXPECT_DOUBLE_EQ(Field(mesh, "PropOpacity", 0), 0.5);
  EXPECT_DOUBLE_EQ(Field(mesh, "PropColor", 1), 0.4);
}

TEST(SDFScenePropsSource, NoPropsAndBadProps)
{
  vtkNew<vtkSDFScenePropsSource> source;
  source->SetSceneText(R"({"sdf": {"type": "sphere"}})");
  source->Update();
  EXPECT_STREQ(source->GetLastError(), "");
  EXPECT_EQ(source->GetOutput()->GetNumberOfBlocks(), 0u);

  sdftest::ErrorCatcher errors(source);
  source->SetSceneText(R"({"sdf": {"type": "sphere"}, "props": [{"type": "teapot"}]})");
  source->Update();
  EXPECT_NE(std::string(source->GetLastError()).find("/props/0/type"), std::string::npos)
    << source->GetLastError();
  EXPECT_EQ(source->GetOutput()->GetNumberOfBlocks(), 0u);
  EXPECT_EQ(errors.Count(), 1u);
  source->SetSceneText(
    R"({"sdf": {"type": "sphere"}, "props": [{"type": "file", "path": "x.vtp"}]})");
  source->Update();
  EXPECT_NE(std::string(source->GetLastError()).find("cannot read"), std::string::npos)
    << source->GetLastError();
}
