// vtkSDFSceneImporter and vtkSDFSceneExporter: every world section of the scene format
// read into real vtkCamera/vtkLight/vtkProperty objects and the SDF mapper, its faults
// named by their JSON pointer, and scenes written back from a render window and read
// again to the same text, the same camera and lights, and the same image.
#include "SDFRenderTestUtilities.h"

#include "vtkActorCollection.h"
#include "vtkAlgorithm.h"
#include "vtkCubeSource.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationStringKey.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLogger.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPlaneSource.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneExporter.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSphereSource.h"

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace
{
using namespace sdftest;
namespace fs = std::filesystem;
using SDFSceneImporter = RenderTest;

// A fresh directory under the test output directory.
fs::path TempDir(const std::string& name)
{
  return sdftest::FreshOutputDirectory("importer-" + name);
}

vtkSmartPointer<vtkSDFScene> SceneFrom(const std::string& json)
{
  auto scene = vtkSmartPointer<vtkSDFScene>::New();
  EXPECT_TRUE(scene->ReadFromString(json)) << scene->GetLastError() << "\n" << json;
  return scene;
}

// Imports into a fresh offscreen window; the importer, its window and renderer.
struct Imported
{
  vtkSmartPointer<vtkRenderWindow> Window = MakeWindow();
  vtkNew<vtkSDFSceneImporter> Importer;
  vtkRenderer* Renderer = nullptr;

  explicit Imported(vtkSDFScene* scene)
  {
    this->Read([&] { this->Importer->SetScene(scene); });
  }
  explicit Imported(const fs::path& file)
  {
    this->Read([&] { this->Importer->SetFileName(file.string().c_str()); });
  }

  template <class F>
  void Read(F setInput)
  {
    setInput();
    this->Importer->SetRenderWindow(this->Window);
    this->Importer->Read();
    EXPECT_STREQ(this->Importer->GetLastError(), "");
    this->Renderer = this->Importer->GetRenderer();
  }
};

// Scene lights (not the kit's) of a renderer.
std::vector<vtkLight*> SceneLights(vtkRenderer* ren)
{
  std::vector<vtkLight*> lights;
  for (int i = 0; i < ren->GetLights()->GetNumberOfItems(); ++i)
  {
    auto* l = vtkLight::SafeDownCast(ren->GetLights()->GetItemAsObject(i));
    if (!l->GetInformation()->Has(vtkSDFSceneImporter::LIGHT_KIT()))
    {
      lights.push_back(l);
    }
  }
  return lights;
}

void ExpectSame3(const double* a, const double* b, const char* what)
{
  for (int i = 0; i < 3; ++i)
  {
    EXPECT_DOUBLE_EQ(a[i], b[i]) << what << "[" << i << "]";
  }
}

struct BadInput
{
  const char* Json;     // a whole scene, its tree valid
  const char* Expected; // a substring of the error: JSON pointer and message
};

// One case per class of fault in the world sections.
const BadInput BadSections[] = {
  { R"J({"sdf": {"type": "sphere"}, "camera": [1]})J",
    "/camera: expected a camera object, got an array" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"viewAngle": 200}})J",
    "/camera/viewAngle: must be an angle in (0, 180) degrees, got 200" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"position": [0, 0, 0]}})J",
    "/camera/focalPoint: must differ from the camera position" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"viewUp": [0, 0, 0]}})J",
    "/camera/viewUp: must not be the zero vector" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"parallel": 1}})J",
    "/camera/parallel: expected true or false, got a number" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"zoom": 2}})J",
    "/camera/zoom: unknown key 'zoom' for a camera" },
  { R"J({"sdf": {"type": "sphere"}, "lights": {}})J",
    "/lights: expected an array of lights, got an object" },
  { R"J({"sdf": {"type": "sphere"}, "lights": [{"type": "headlight"}, {"type": "spot"}]})J",
    "/lights/1/type: unknown light type 'spot' (expected headlight, camera or scene)" },
  { R"J({"sdf": {"type": "sphere"}, "lights": [{"intensity": -1}]})J",
    "/lights/0/intensity: must be a non-negative number, got -1" },
  { R"J({"sdf": {"type": "sphere"}, "lights": [{"coneAngle": 0}]})J",
    "/lights/0/coneAngle: must be an angle in (0, 180] degrees, got 0" },
  { R"J({"sdf": {"type": "sphere"}, "lights": [{"position": [1, 2, 3], "focalPoint": [1, 2, 3]}]})J",
    "/lights/0/focalPoint: must differ from the light position" },
  { R"J({"sdf": {"type": "sphere"}, "lights": [{"color": [1, 1, 1, 1]}]})J",
    "/lights/0/color: expected an array of 3 numbers, got 4 items" },
  { R"J({"sdf": {"type": "sphere"}, "material": {"specular": 2}})J",
    "/material/specular: must be a number in [0, 1], got 2" },
  { R"J({"sdf": {"type": "sphere"}, "material": {"specularPower": 200}})J",
    "/material/specularPower: must be a number in [0, 128], got 200" },
  { R"J({"sdf": {"type": "sphere"}, "material": {"shininess": 2}})J",
    "/material/shininess: unknown key 'shininess' for a material" },
  { R"J({"sdf": {"type": "sphere"}, "coloring": {"mode": "rainbow"}})J",
    "/coloring/mode: unknown coloring mode 'rainbow' (expected solid, nodes, steps or distance)" },
  { R"J({"sdf": {"type": "sphere"}, "coloring": {"mode": "distance"}})J",
    "/coloring/colorSDF: \"distance\" coloring needs a colorSDF node" },
  { R"J({"sdf": {"type": "sphere"}, "coloring": {"scalarRange": [1, 0]}})J",
    "/coloring/scalarRange: the minimum must be below the maximum, got [1, 0]" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"size": [800]}})J",
    "/render/size: expected an array of 2 integers [width, height], got 1 items" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"size": [800, 60.5]}})J",
    "/render/size/1: must be an integer >= 1, got 60.5" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"maxSteps": 0}})J",
    "/render/maxSteps: must be an integer >= 1, got 0" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"shadows": "yes"}})J",
    "/render/shadows: expected true, false, \"off\", \"soft\", \"map\" or \"both\", got \"yes\"" },
  { R"J({"sdf": {"type": "sphere"}, "camera": {"position": [0, 0, 5], "focalPoint": [0, 0, 0], "viewUp": [0, 0, 2]}})J",
    "/camera/viewUp: must not be parallel to the view direction (focalPoint - position)" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"shadows": 1}})J",
    "/render/shadows: expected true, false, \"off\", \"soft\", \"map\" or \"both\", got a number" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"bounds": [0, 1, 0, 1, 2, 1]}})J",
    "/render/bounds: must be [xmin, xmax, ymin, ymax, zmin, zmax] with each min below its max" },
  { R"J({"sdf": {"type": "sphere"}, "render": {"background": [0, 0, -1]}})J",
    "/render/background/2: must be a number in [0, 1], got -1" },
  { R"J({"sdf": {"type": "sphere"}, "props": {}})J",
    "/props: expected an array of props, got an object" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"radius": 1}]})J",
    "/props/0: missing prop \"type\"" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "torus"}]})J",
    "/props/0/type: unknown prop type 'torus' (expected plane, sphere, cube, cylinder or file)" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "sphere"}, {"type": "cube", "radius": 1}]})J",
    "/props/1/radius: unknown key 'radius' for a cube prop" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "plane", "size": [1, 2, 3]}]})J",
    "/props/0/size: expected an array of 2 numbers, got 3 items" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "cube", "size": [1, 0, 3]}]})J",
    "/props/0/size/1: must be a positive number, got 0" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "sphere", "resolution": 2}]})J",
    "/props/0/resolution: must be an integer >= 3, got 2" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "file"}]})J",
    "/props/0/path: missing: a file prop needs a path" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "file", "path": ""}]})J",
    "/props/0/path: expected a file name" },
  { R"J({"sdf": {"type": "sphere"}, "props": [{"type": "cylinder", "opacity": 1.5}]})J",
    "/props/0/opacity: must be a number in [0, 1], got 1.5" },
};
}

//------------------------------------------------------------------------------
// vtkSDFScene reads these (their trees are fine); importing them fails at the fault's
// JSON pointer, once through VTK's output window, and adds nothing to the renderer.
TEST_F(SDFSceneImporter, MalformedSectionsNameThePath)
{
  OutputCapture output;
  for (const BadInput& bad : BadSections)
  {
    vtkSmartPointer<vtkSDFScene> scene = SceneFrom(bad.Json);
    vtkNew<vtkSDFSceneImporter> importer;
    importer->SetScene(scene);
    const int before = output.Count();
    EXPECT_FALSE(importer->ReadScene()) << bad.Json;
    const std::string error = importer->GetLastError();
    EXPECT_NE(error.find(bad.Expected), std::string::npos)
      << "input:    " << bad.Json << "\nexpected: " << bad.Expected << "\ngot:      " << error;
    EXPECT_EQ(output.Count(), before + 1) << bad.Json;
    EXPECT_NE(output.Last().find(bad.Expected), std::string::npos) << output.Last();

    vtkSmartPointer<vtkRenderWindow> win = MakeWindow();
    vtkSmartPointer<vtkRenderer> ren = AddRenderer(win);
    importer->SetRenderWindow(win);
    importer->Read();
    EXPECT_EQ(std::string(importer->GetLastError()), error);
    EXPECT_EQ(ren->GetActors()->GetNumberOfItems(), 0) << bad.Json;
    EXPECT_EQ(ren->GetLights()->GetNumberOfItems(), 0) << bad.Json;
  }
}

// With VTK's warnings off every fault is still found, at the same path.
TEST_F(SDFSceneImporter, FaultsAreFoundWithWarningsOff)
{
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  for (const BadInput& bad : BadSections)
  {
    vtkNew<vtkSDFSceneImporter> importer;
    importer->SetScene(SceneFrom(bad.Json));
    EXPECT_FALSE(importer->ReadScene()) << bad.Json;
    const std::string expected = bad.Expected;
    const std::string where = expected.substr(0, expected.find(": "));
    EXPECT_EQ(std::string(importer->GetLastError()).compare(0, where.size(), where), 0)
      << "expected: " << expected << "\ngot:      " << importer->GetLastError();
  }
  vtkObject::SetGlobalWarningDisplay(display);
}

// Files prefix their name to the fault; a scene without a file or a tree is refused.
TEST_F(SDFSceneImporter, FileErrorsNameTheFile)
{
  OutputCapture output;
  const fs::path dir = TempDir("errors");
  std::ofstream(dir / "bad.json") << R"J({"sdf": {"type": "sphere"}, "render": {"maxSteps": 0}})J";
  vtkNew<vtkSDFSceneImporter> importer;
  importer->SetFileName((dir / "bad.json").string().c_str());
  EXPECT_FALSE(importer->ReadScene());
  EXPECT_EQ(std::string(importer->GetLastError()),
    (dir / "bad.json").string() + ": /render/maxSteps: must be an integer >= 1, got 0");
  std::ofstream(dir / "badtree.json") << R"J({"sdf": {"type": "sphere", "radius": -2}})J";
  importer->SetFileName((dir / "badtree.json").string().c_str());
  EXPECT_FALSE(importer->ReadScene());
  EXPECT_NE(
    std::string(importer->GetLastError()).find("badtree.json: /sdf/radius: must be a positive"),
    std::string::npos)
    << importer->GetLastError();
  EXPECT_EQ(output.Count(), 2); // once each, from the importer
  vtkNew<vtkSDFSceneImporter> empty;
  EXPECT_FALSE(empty->ReadScene());
  EXPECT_STREQ(
    empty->GetLastError(), "no scene to import: set a FileName, an InputString or a Scene");
  // Scene text: its faults name the JSON pointer, without a file name.
  empty->SetInputString(R"J({"sdf": {"type": "sphere"}, "lights": [{"type": "spot"}]})J");
  EXPECT_FALSE(empty->ReadScene());
  EXPECT_EQ(std::string(empty->GetLastError()).compare(0, 17, "/lights/0/type: u"), 0)
    << empty->GetLastError();
  empty->SetInputString(R"J({"sdf": {"type": "sphere", "radius": 2}, "time": 3})J");
  ASSERT_TRUE(empty->ReadScene()) << empty->GetLastError();
  EXPECT_EQ(empty->GetScene()->GetTime(), 3.0);
  EXPECT_EQ(empty->GetSDFMapper()->GetTime(), 3.0);

  // A missing mesh file, or one of an unknown format: Read() adds nothing.
  std::ofstream(dir / "props.json") << R"J({"sdf": {"type": "sphere"}, "props": [
    {"type": "sphere"}, {"type": "file", "path": "meshes/none.vtp"}]})J";
  std::ofstream(dir / "odd.json")
    << R"J({"sdf": {"type": "sphere"}, "props": [{"type": "file", "path": "odd.xyz"}]})J";
  std::ofstream(dir / "odd.xyz") << "not a mesh";
  const std::pair<const char*, std::string> faults[] = {
    { "props.json",
      ": /props/1/path: cannot read '" + (dir / "meshes" / "none.vtp").string() + "'" },
    { "odd.json",
      ": /props/0/path: unknown mesh format '.xyz' (expected .vtp, .vtk, .stl, .ply or .obj)" },
  };
  for (const auto& fault : faults)
  {
    vtkSmartPointer<vtkRenderWindow> win = MakeWindow();
    vtkSmartPointer<vtkRenderer> ren = AddRenderer(win);
    importer->SetFileName((dir / fault.first).string().c_str());
    EXPECT_TRUE(importer->ReadScene()) << importer->GetLastError(); // files load in Read()
    importer->SetRenderWindow(win);
    importer->Read();
    EXPECT_EQ(std::string(importer->GetLastError()), (dir / fault.first).string() + fault.second);
    EXPECT_EQ(ren->GetActors()->GetNumberOfItems(), 0);
  }
}

//------------------------------------------------------------------------------
// Every key of every section reaches the VTK object it describes.
TEST_F(SDFSceneImporter, ImportsEverySetting)
{
  const fs::path dir = TempDir("every");
  fs::create_directories(dir / "meshes");
  // A legacy VTK triangle for the file prop (IOLegacy's reader, relative to the scene).
  std::ofstream(dir / "meshes" / "tri.vtk")
    << "# vtk DataFile Version 3.0\ntri\nASCII\n"
       "DATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
       "POLYGONS 1 4\n3 0 1 2\n";
  std::ofstream(dir / "scene.json") << R"J({
    "sdf": {"type": "sphere", "radius": "2+sin(t)", "color": [0.5, 0.25, 1]},
    "time": 1.25,
    "camera": {"position": [1, 2, 30], "focalPoint": [0, 1, 0], "viewUp": [0, 0, 1],
      "viewAngle": 40, "parallel": true, "parallelScale": 12.5},
    "lights": [
      {"type": "headlight", "color": [1, 0.9, 0.8], "intensity": 0.5},
      {"type": "camera", "position": [1, 1, 1], "focalPoint": [0, 0, 0], "color": [1, 1, 1],
        "intensity": 0.25, "positional": true, "coneAngle": 45},
      {"type": "scene", "position": [0, 50, 0], "focalPoint": [0, 0, 0.5], "color": [0.2, 0.3, 0.4],
        "intensity": 2, "positional": false, "coneAngle": 180}
    ],
    "material": {"color": [0.1, 0.2, 0.3], "ambient": 0.15, "diffuse": 0.7, "specular": 0.4,
      "specularPower": 64, "opacity": 0.8},
    "coloring": {"mode": "distance", "colorSDF": {"type": "plane", "offset": -1},
      "scalarRange": [-2, 5.5]},
    "render": {"size": [1024, 768], "background": [0, 0.1, 0.2], "shadows": true,
      "ambientOcclusion": true, "maxSteps": 512, "lightKit": true},
    "props": [
      {"type": "plane", "center": [0, -3, 0], "normal": [0, 1, 0.5], "size": [40, 30],
        "resolution": 4, "color": [0.6, 0.6, 0.6], "opacity": 1},
      {"type": "sphere", "center": [3, 0, 0], "radius": 1.5, "resolution": 24,
        "color": [1, 0, 0], "opacity": 0.5},
      {"type": "cube", "center": [-3, 0, 0], "size": [1, 2, 3], "color": [0, 1, 0], "opacity": 1},
      {"type": "cylinder", "center": [0, 0, 3], "radius": 0.5, "height": 4, "normal": [1, 0, 0],
        "resolution": 16, "color": [0, 0, 1], "opacity": 1},
      {"type": "file", "path": "meshes/tri.vtk", "color": [1, 1, 0], "opacity": 0.25}
    ]
})J";
  Imported in(dir / "scene.json");
  vtkSDFSceneImporter* importer = in.Importer;
  vtkRenderer* ren = in.Renderer;
  ASSERT_TRUE(ren);
  vtkCamera* cam = ren->GetActiveCamera();
  const double position[3] = { 1, 2, 30 };
  ExpectSame3(cam->GetPosition(), position, "camera position");
  EXPECT_DOUBLE_EQ(cam->GetViewUp()[2], 1.0);
  EXPECT_EQ(cam->GetViewAngle(), 40.0);
  EXPECT_TRUE(cam->GetParallelProjection());
  EXPECT_EQ(cam->GetParallelScale(), 12.5);
  EXPECT_TRUE(importer->GetCameraParallelScaleGiven());

  // The light kit's five lights, then the scene's three.
  EXPECT_EQ(ren->GetLights()->GetNumberOfItems(), 8);
  std::vector<vtkLight*> lights = SceneLights(ren);
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(lights[0]->GetLightType(), VTK_LIGHT_TYPE_HEADLIGHT);
  EXPECT_EQ(lights[1]->GetLightType(), VTK_LIGHT_TYPE_CAMERA_LIGHT);
  EXPECT_EQ(lights[2]->GetLightType(), VTK_LIGHT_TYPE_SCENE_LIGHT);
  EXPECT_EQ(lights[0]->GetIntensity(), 0.5);
  EXPECT_EQ(lights[0]->GetDiffuseColor()[1], 0.9);
  EXPECT_TRUE(lights[1]->GetPositional());
  EXPECT_EQ(lights[1]->GetConeAngle(), 45.0);
  EXPECT_EQ(lights[2]->GetFocalPoint()[2], 0.5);
  EXPECT_EQ(lights[2]->GetDiffuseColor()[1], 0.3);
  EXPECT_EQ(lights[2]->GetIntensity(), 2.0);

  vtkProperty* material = importer->GetSDFActor()->GetProperty();
  EXPECT_EQ(material->GetDiffuseColor()[2], 0.3);
  EXPECT_EQ(material->GetAmbient(), 0.15);
  EXPECT_EQ(material->GetDiffuse(), 0.7);
  EXPECT_EQ(material->GetSpecular(), 0.4);
  EXPECT_EQ(material->GetSpecularPower(), 64.0);
  EXPECT_EQ(material->GetOpacity(), 0.8);

  vtkSDFMapper* mapper = importer->GetSDFMapper();
  EXPECT_EQ(mapper->GetSDF(), importer->GetScene()->GetSDF());
  EXPECT_EQ(mapper->GetTime(), 1.25);
  EXPECT_EQ(mapper->GetColoringMode(), vtkSDFMapper::DISTANCE);
  ASSERT_TRUE(mapper->GetColorSDF());
  EXPECT_STREQ(mapper->GetColorSDF()->GetNodeType(), "plane");
  EXPECT_EQ(mapper->GetColorRange()[0], -2.0);
  EXPECT_EQ(mapper->GetColorRange()[1], 5.5);
  EXPECT_EQ(mapper->GetMaximumSteps(), 512);
  EXPECT_TRUE(mapper->GetShadows());
  EXPECT_TRUE(mapper->GetAmbientOcclusion());
  EXPECT_FALSE(vtkSDFSceneImporter::UsesShadowMaps(ren)); // "shadows": true is soft only
  EXPECT_EQ(ren->GetBackground()[2], 0.2);
  EXPECT_EQ(in.Window->GetSize()[0], 1024);
  EXPECT_EQ(in.Window->GetSize()[1], 768);

  // The SDF actor, then one actor per prop, each tagged with its description.
  EXPECT_EQ(ren->GetActors()->GetNumberOfItems(), 6);
  ASSERT_EQ(importer->GetNumberOfPropActors(), 5);
  auto* plane = vtkPlaneSource::SafeDownCast(importer->GetPropSource(0));
  ASSERT_TRUE(plane);
  EXPECT_EQ(plane->GetCenter()[1], -3.0);
  EXPECT_NEAR(plane->GetNormal()[2], 0.5 / std::sqrt(1.25), 1e-12);
  double p1[3], origin[3];
  plane->GetPoint1(p1);
  plane->GetOrigin(origin);
  EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(p1, origin)), 40.0, 1e-9);
  auto* sphere = vtkSphereSource::SafeDownCast(importer->GetPropSource(1));
  ASSERT_TRUE(sphere);
  EXPECT_EQ(sphere->GetRadius(), 1.5);
  EXPECT_EQ(sphere->GetThetaResolution(), 24);
  EXPECT_EQ(importer->GetPropActor(1)->GetProperty()->GetOpacity(), 0.5);
  auto* cube = vtkCubeSource::SafeDownCast(importer->GetPropSource(2));
  ASSERT_TRUE(cube);
  EXPECT_EQ(cube->GetZLength(), 3.0);
  // The cylinder along X: its bounds are 4 long in x around the centre (0, 0, 3).
  double b[6];
  importer->GetPropActor(3)->GetBounds(b);
  EXPECT_NEAR(b[1] - b[0], 4.0, 1e-6);
  EXPECT_NEAR(0.5 * (b[4] + b[5]), 3.0, 1e-6);
  // The file prop: the triangle read from the scene's directory.
  importer->GetPropActor(4)->GetBounds(b);
  EXPECT_EQ(b[1], 1.0);
  EXPECT_EQ(importer->GetPropActor(4)->GetProperty()->GetOpacity(), 0.25);
  vtkInformation* keys = importer->GetPropActor(2)->GetPropertyKeys();
  ASSERT_TRUE(keys && keys->Has(vtkSDFSceneImporter::DESCRIPTION()));
  EXPECT_STREQ(keys->Get(vtkSDFSceneImporter::DESCRIPTION()),
    R"J({"type":"cube","center":[-3,0,0],"size":[1,2,3],"color":[0,1,0],"opacity":1})J");
}

// Without sections the defaults are VTK's and the format's; no camera resets the view.
TEST_F(SDFSceneImporter, DefaultsAndCameraReset)
{
  Imported in(SceneFrom(R"J({"sdf": {"type": "sphere", "center": [10, 0, 0]}})J"));
  vtkCamera* cam = in.Renderer->GetActiveCamera();
  EXPECT_DOUBLE_EQ(cam->GetFocalPoint()[0], 10.0); // reset onto the sphere
  EXPECT_FALSE(in.Importer->GetCameraParallelScaleGiven());
  EXPECT_EQ(in.Renderer->GetLights()->GetNumberOfItems(), 0); // VTK's headlight follows
  vtkSDFMapper* mapper = in.Importer->GetSDFMapper();
  EXPECT_EQ(mapper->GetColoringMode(), vtkSDFMapper::SOLID);
  EXPECT_EQ(mapper->GetMaximumSteps(), 256);
  EXPECT_FALSE(mapper->GetShadows());
  EXPECT_FALSE(mapper->GetAmbientOcclusion());
  EXPECT_GT(mapper->GetProxyBounds()[0], mapper->GetProxyBounds()[1]);
  EXPECT_EQ(in.Window->GetSize()[0], 800);
  EXPECT_EQ(in.Window->GetSize()[1], 600);
  EXPECT_DOUBLE_EQ(in.Renderer->GetBackground()[2], 0.43);
  EXPECT_EQ(in.Importer->GetSDFActor()->GetProperty()->GetDiffuse(), 1.0);
}

// "shadows" takes the booleans (soft shadows) and the modes with shadow maps; "bounds" is
// the box to trace. Both reach the renderer and are written back as they were given.
TEST_F(SDFSceneImporter, ShadowModesAndBoundsRoundTrip)
{
  struct Mode
  {
    const char* Text;
    bool Soft;
    bool Maps;
    const char* Written;
  };
  const Mode modes[] = { { "false", false, false, "false" }, { "true", true, false, "true" },
    { "\"off\"", false, false, "false" }, { "\"soft\"", true, false, "true" },
    { "\"map\"", false, true, "\"map\"" }, { "\"both\"", true, true, "\"both\"" } };
  const fs::path dir = TempDir("shadows");
  for (const Mode& m : modes)
  {
    Imported in(SceneFrom(std::string(R"J({"sdf": {"type": "plane"}, "render": )J") +
      R"J({"bounds": [-1, 1, -2, 2, -3, 3], "shadows": )J" + m.Text + "}}"));
    EXPECT_EQ(in.Importer->GetSDFMapper()->GetShadows(), m.Soft) << m.Text;
    EXPECT_EQ(vtkSDFSceneImporter::UsesShadowMaps(in.Renderer), m.Maps) << m.Text;
    const double* b = in.Importer->GetSDFMapper()->GetProxyBounds();
    EXPECT_TRUE(b[0] == -1 && b[1] == 1 && b[2] == -2 && b[3] == 2 && b[4] == -3 && b[5] == 3);
    vtkNew<vtkSDFSceneExporter> exporter;
    exporter->SetRenderWindow(in.Window);
    exporter->SetFileName((dir / "scene.json").string().c_str());
    exporter->Write();
    ASSERT_STREQ(exporter->GetLastError(), "");
    const std::string text = ReadText(dir / "scene.json");
    EXPECT_NE(text.find(std::string("\"shadows\": ") + m.Written + ","), std::string::npos) << text;
    EXPECT_NE(text.find("\"bounds\": [-1, 1, -2, 2, -3, 3]"), std::string::npos) << text;
  }
}

// A translucent actor turns dual depth peeling on (and multisampling off, which VTK 9.2's
// peeling needs): a flat red sphere of opacity 0.5 over black shows its front and back
// layers, 0.5 + 0.5 x 0.5 = 0.75 of red at its centre. An opaque scene keeps the window's
// multisampling and VTK's default translucency.
TEST_F(SDFSceneImporter, TranslucentScenesArePeeled)
{
  for (const double opacity : { 0.5, 1.0 })
  {
    auto win = MakeWindow(100, 100);
    win->SetMultiSamples(8);
    vtkNew<vtkSDFSceneImporter> importer;
    importer->SetInputString(
      (R"J({"sdf": {"type": "sphere"}, "render": {"size": [100, 100],)J"
       R"J( "background": [0, 0, 0]}, "material": {"color": [1, 0, 0], "ambient": 1,)J"
       R"J( "diffuse": 0, "opacity": )J" +
        std::to_string(opacity) + "}}")
        .c_str());
    importer->SetRenderWindow(win);
    importer->Read();
    ASSERT_STREQ(importer->GetLastError(), "");
    vtkRenderer* ren = importer->GetRenderer();
    const bool translucent = opacity < 1.0;
    EXPECT_EQ(ren->GetUseDepthPeeling(), translucent ? 1 : 0);
    EXPECT_EQ(win->GetMultiSamples(), translucent ? 0 : 8);
    win->Render();
    const RGBImage img = GrabRGB(win);
    const unsigned char* centre = img.At(50, 50);
    EXPECT_NEAR(centre[0], translucent ? 0.75 * 255 : 255, 3) << "opacity " << opacity;
    EXPECT_EQ(centre[1], 0);
  }
}

//------------------------------------------------------------------------------
// The default scene's camera, lights, props and settings, as imported.
TEST_F(SDFSceneImporter, DefaultSceneFramesItsScene)
{
  Imported in(vtk::TakeSmartPointer(vtkSDFDefaultScene::CreateScene()));
  vtkSDFSceneImporter* importer = in.Importer;
  vtkSDFNode* sdf = importer->GetScene()->GetSDF();
  sdf->SetTime(0.5);
  // Props: a ground plane at the column's foot and a sphere half inside the blend.
  ASSERT_EQ(importer->GetNumberOfPropActors(), 2);
  auto* ground = vtkPlaneSource::SafeDownCast(importer->GetPropSource(0));
  ASSERT_TRUE(ground);
  EXPECT_EQ(ground->GetCenter()[1], -20.5);
  double o[3], p1[3], p2[3];
  ground->GetOrigin(o);
  ground->GetPoint1(p1);
  ground->GetPoint2(p2);
  EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(o, p1)), 80.0, 1e-9);
  EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(o, p2)), 80.0, 1e-9);
  double x[3] = { 0, -20.5, 0 };
  EXPECT_NEAR(sdf->EvaluateFunction(x), 0.0, 1e-4); // the column stands on it
  auto* ball = vtkSphereSource::SafeDownCast(importer->GetPropSource(1));
  ASSERT_TRUE(ball);
  EXPECT_NEAR(ball->GetRadius(), 2.5, 1e-12);
  EXPECT_NEAR(sdf->EvaluateFunction(ball->GetCenter()), 0.0, 0.05); // its centre on the blend

  // A light kit and a scene light above the scene; soft shadows, shadow maps and AO.
  std::vector<vtkLight*> lights = SceneLights(in.Renderer);
  ASSERT_EQ(lights.size(), 1u);
  EXPECT_EQ(lights[0]->GetLightType(), VTK_LIGHT_TYPE_SCENE_LIGHT);
  EXPECT_GT(lights[0]->GetPosition()[1], 20.5);
  EXPECT_GT(in.Renderer->GetLights()->GetNumberOfItems(), 1);
  vtkSDFMapper* mapper = importer->GetSDFMapper();
  EXPECT_TRUE(mapper->GetShadows());
  EXPECT_TRUE(vtkSDFSceneImporter::UsesShadowMaps(in.Renderer));
  EXPECT_TRUE(mapper->GetAmbientOcclusion());
  EXPECT_EQ(mapper->GetMaximumSteps(), 256);
  EXPECT_EQ(mapper->GetColoringMode(), vtkSDFMapper::NODES);

  // The camera sees the whole column and the blend: every corner of the column and
  // points around the torus lie within the view angle (vertical) and the horizontal
  // angle of the window.
  vtkCamera* cam = in.Renderer->GetActiveCamera();
  EXPECT_EQ(cam->GetViewAngle(), 30.0);
  const int* size = in.Window->GetSize();
  EXPECT_EQ(size[0], 800);
  EXPECT_EQ(size[1], 600);
  double d[3], right[3], up[3];
  cam->GetDirectionOfProjection(d);
  vtkMath::Cross(d, cam->GetViewUp(), right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, d, up);
  const double tanV = std::tan(vtkMath::RadiansFromDegrees(cam->GetViewAngle() / 2));
  const double tanH = tanV * size[0] / size[1];
  std::vector<std::array<double, 3>> points;
  for (double px : { -3.5, 3.5 })
    for (double py : { -20.5, 20.5 })
      for (double pz : { -3.5, 3.5 })
        points.push_back({ px, py, pz });
  const double pi = vtkMath::Pi();
  for (int i = 0; i < 24; ++i)
  {
    points.push_back({ 8 * std::cos(i * pi / 12), 3.5, 8 * std::sin(i * pi / 12) });
    points.push_back({ 8 * std::cos(i * pi / 12), -3.5, 8 * std::sin(i * pi / 12) });
  }
  const double* eye = cam->GetPosition();
  for (const auto& p : points)
  {
    const double q[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
    const double depth = vtkMath::Dot(q, d);
    EXPECT_LT(std::fabs(vtkMath::Dot(q, up)) / depth, tanV) << p[0] << " " << p[1] << " " << p[2];
    EXPECT_LT(std::fabs(vtkMath::Dot(q, right)) / depth, tanH)
      << p[0] << " " << p[1] << " " << p[2];
  }
}

// UpdateTimeStep moves the imported trees and the mapper, without a re-import.
TEST_F(SDFSceneImporter, TimeSteps)
{
  Imported in(vtk::TakeSmartPointer(vtkSDFDefaultScene::CreateScene()));
  vtkActor* actor = in.Importer->GetSDFActor();
  EXPECT_EQ(in.Importer->GetNumberOfAnimations(), 1);
  EXPECT_EQ(in.Importer->GetAnimationName(0), "time");
  EXPECT_TRUE(in.Importer->IsAnimationEnabled(0));
  in.Importer->UpdateTimeStep(2.0);
  EXPECT_EQ(in.Importer->GetSDFActor(), actor);
  EXPECT_EQ(in.Importer->GetSDFMapper()->GetTime(), 2.0);
  EXPECT_EQ(in.Importer->GetScene()->GetSDF()->GetTime(), 2.0);
  EXPECT_EQ(in.Renderer->GetActors()->GetNumberOfItems(), 3);
  Imported still(SceneFrom(R"J({"sdf": {"type": "sphere"}})J"));
  EXPECT_EQ(still.Importer->GetNumberOfAnimations(), 0);
  EXPECT_EQ(still.Importer->GetAnimationName(0), "");
  EXPECT_NE(still.Importer->GetOutputsDescription().find("SDF: sphere"), std::string::npos);
}

//------------------------------------------------------------------------------
// Imported and exported again, each example scene gives its own text back: the tables
// write every key the importer read, in the file's order, and the tags bring back the
// light kit and the props' descriptions.
TEST_F(SDFSceneImporter, ExportWritesTheExampleScenesBack)
{
  const fs::path dir = TempDir("examples");
  int count = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SDFTRACE_SCENES_DIR)))
  {
    if (entry.path().extension() != ".json")
    {
      continue;
    }
    ++count;
    Imported in(entry.path());
    vtkNew<vtkSDFSceneExporter> exporter;
    exporter->SetRenderWindow(in.Window);
    const fs::path out = dir / entry.path().filename();
    exporter->SetFileName(out.string().c_str());
    exporter->Write();
    ASSERT_STREQ(exporter->GetLastError(), "") << entry.path();
    EXPECT_EQ(ReadText(out), ReadText(entry.path())) << entry.path();
  }
  EXPECT_GE(count, 4);
}

// Import, add a mesh, export, import again: the same camera and lights and the same image;
// the mesh comes back as a file prop written beside the JSON.
TEST_F(SDFSceneImporter, RoundTripRendersTheSame)
{
  const fs::path dir = TempDir("roundtrip");
  const int w = 160, h = 120;
  Imported first(vtk::TakeSmartPointer(vtkSDFDefaultScene::CreateScene()));
  first.Importer->SetShadowMapResolution(256);
  vtkSDFSceneImporter::UseShadowMaps(first.Renderer, 256);
  first.Window->SetSize(w, h);
  // A mesh the scene did not have, moved by its actor's matrix.
  vtkSmartPointer<vtkActor> extra = MeshSphereActor(0, 0, 0, 2.0, 32);
  extra->SetPosition(0, -10, 3);
  extra->GetProperty()->SetColor(0.95, 0.9, 0.3);
  first.Renderer->AddActor(extra);
  first.Renderer->ResetCameraClippingRange();
  first.Window->Render();
  const RGBImage before = GrabRGB(first.Window);

  vtkNew<vtkSDFSceneExporter> exporter;
  exporter->SetRenderWindow(first.Window);
  exporter->SetFileName((dir / "scene.json").string().c_str());
  exporter->Write();
  ASSERT_STREQ(exporter->GetLastError(), "");
  EXPECT_TRUE(fs::exists(dir / "scene-prop2.vtp"));
  const std::string text = ReadText(dir / "scene.json");
  EXPECT_NE(text.find(R"J("path": "scene-prop2.vtp")J"), std::string::npos) << text;

  vtkNew<vtkSDFSceneImporter> second;
  second->SetShadowMapResolution(256);
  vtkSmartPointer<vtkRenderWindow> win = MakeWindow();
  second->SetFileName((dir / "scene.json").string().c_str());
  second->SetRenderWindow(win);
  second->Read();
  ASSERT_STREQ(second->GetLastError(), "");
  vtkRenderer* ren = second->GetRenderer();
  EXPECT_EQ(win->GetSize()[0], w);
  EXPECT_EQ(win->GetSize()[1], h);
  EXPECT_EQ(ren->GetActors()->GetNumberOfItems(), 4);
  double b0[6], b1[6];
  extra->GetBounds(b0);
  second->GetPropActor(2)->GetBounds(b1);
  for (int i = 0; i < 6; ++i)
  {
    EXPECT_NEAR(b0[i], b1[i], 1e-5) << i;
  }
  vtkCamera* c0 = first.Renderer->GetActiveCamera();
  vtkCamera* c1 = ren->GetActiveCamera();
  ExpectSame3(c0->GetPosition(), c1->GetPosition(), "camera position");
  ExpectSame3(c0->GetFocalPoint(), c1->GetFocalPoint(), "camera focal point");
  ExpectSame3(c0->GetViewUp(), c1->GetViewUp(), "camera view-up");
  EXPECT_EQ(c0->GetViewAngle(), c1->GetViewAngle());
  EXPECT_EQ(ren->GetLights()->GetNumberOfItems(), first.Renderer->GetLights()->GetNumberOfItems());
  std::vector<vtkLight*> l0 = SceneLights(first.Renderer), l1 = SceneLights(ren);
  ASSERT_EQ(l0.size(), l1.size());
  for (size_t i = 0; i < l0.size(); ++i)
  {
    EXPECT_EQ(l0[i]->GetLightType(), l1[i]->GetLightType());
    ExpectSame3(l0[i]->GetPosition(), l1[i]->GetPosition(), "light position");
    ExpectSame3(l0[i]->GetDiffuseColor(), l1[i]->GetDiffuseColor(), "light colour");
    EXPECT_EQ(l0[i]->GetIntensity(), l1[i]->GetIntensity());
  }
  ren->ResetCameraClippingRange();
  win->Render();
  const RGBImage after = GrabRGB(win);
  const ImageDiff diff = Compare(before, after, 8);
  if (diff.Max > 8)
  {
    WritePNG(before, "importer-roundtrip-before");
    WritePNG(after, "importer-roundtrip-after");
  }
  // The mesh's points were moved by its matrix on the CPU, not the GPU: float rounding
  // may move an edge pixel; nothing else differs.
  EXPECT_LT(diff.Mean, 0.05) << diff;
  EXPECT_LT(diff.FractionAbove(), 0.001) << diff;
  EXPECT_GT(before.CountNonBackground(), static_cast<size_t>(w * h / 2));
}

// Nothing to write without an SDF actor, or without a file name.
TEST_F(SDFSceneImporter, ExporterErrors)
{
  OutputCapture output;
  vtkSmartPointer<vtkRenderWindow> win = MakeWindow();
  vtkSmartPointer<vtkRenderer> ren = AddRenderer(win);
  ren->AddActor(MeshSphereActor(0, 0, 0, 1.0, 8));
  const fs::path dir = TempDir("exporter");
  vtkNew<vtkSDFSceneExporter> exporter;
  exporter->SetRenderWindow(win);
  exporter->Write();
  EXPECT_STREQ(exporter->GetLastError(), "no FileName to write the scene to");
  exporter->SetFileName((dir / "none.json").string().c_str());
  exporter->Write();
  EXPECT_NE(
    std::string(exporter->GetLastError()).find("the renderer has no SDF actor"), std::string::npos)
    << exporter->GetLastError();
  EXPECT_FALSE(fs::exists(dir / "none.json"));
  EXPECT_EQ(output.Count(), 2);
  // An SDF actor alone: the renderer's own state, VTK's defaults where it has none.
  ren->AddActor(SDFActor(SphereScene()));
  exporter->SetFileName((dir / "missing" / "x.json").string().c_str());
  exporter->Write();
  EXPECT_NE(std::string(exporter->GetLastError()).find("does not exist"), std::string::npos)
    << exporter->GetLastError();
  exporter->SetFileName((dir / "sphere.json").string().c_str());
  exporter->Write();
  ASSERT_STREQ(exporter->GetLastError(), "");
  Imported back(dir / "sphere.json");
  EXPECT_EQ(back.Importer->GetNumberOfPropActors(), 1); // the mesh sphere, as a file prop
  EXPECT_STREQ(back.Importer->GetScene()->GetSDF()->GetNodeType(), "sphere");
}

// Every section snippet of docs/scene-format.md imports (as a scene with a sphere).
TEST_F(SDFSceneImporter, DocumentationSectionsImport)
{
  const fs::path doc = fs::path(SDFTRACE_SCENES_DIR) / ".." / ".." / "docs" / "scene-format.md";
  ASSERT_TRUE(fs::exists(doc)) << doc;
  int scenes = 0;
  for (std::string block : JsonBlocks(doc))
  {
    if (block.find_first_not_of(" \n") == block.find("{\"type\""))
    {
      continue; // a node
    }
    if (block.find("\"sdf\"") == std::string::npos)
    {
      block.insert(block.find('{') + 1, R"J("sdf": {"type": "sphere"}, )J");
    }
    vtkNew<vtkSDFSceneImporter> importer;
    importer->SetScene(SceneFrom(block));
    EXPECT_TRUE(importer->ReadScene()) << importer->GetLastError() << "\n" << block;
    ++scenes;
  }
  EXPECT_GE(scenes, 8);
}
