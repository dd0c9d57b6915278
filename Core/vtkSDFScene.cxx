#include "vtkSDFScene.h"

#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSDFNode.h"
#include "vtkSDFSceneIO.h"
#include "vtkSmartPointer.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSDFScene);

namespace
{
struct Light
{
  int Type = vtkSDFScene::SCENE_LIGHT;
  double Position[3] = { 0.0, 0.0, 1.0 };
  double FocalPoint[3] = { 0.0, 0.0, 0.0 };
  double Color[3] = { 1.0, 1.0, 1.0 };
  double Intensity = 1.0;
  bool Positional = false;
  double ConeAngle = 30.0;
};

struct Prop
{
  int Type = vtkSDFScene::SPHERE_PROP;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Normal[3] = { 0.0, 1.0, 0.0 };
  double Size[3] = { 1.0, 1.0, 1.0 };
  double Radius = 0.5;
  double Height = 1.0;
  int Resolution = 32;
  std::string Path;
  double Color[3] = { 1.0, 1.0, 1.0 };
  double Opacity = 1.0;
};

const char* const LightTypeNames[] = { "headlight", "camera", "scene" }; // VTK values 1, 2, 3
const char* const ColoringNames[] = { "solid", "nodes", "steps", "distance" };
const char* const PropTypeNames[] = { "plane", "sphere", "cube", "cylinder", "file" };
}

struct vtkSDFScene::Internals
{
  std::vector<Light> Lights;
  std::vector<Prop> Props;
  std::string LastError;
};

namespace
{
using Json = nlohmann::ordered_json;

std::string Member(const std::string& path, const std::string& key)
{
  std::string out = path + "/";
  for (char c : key)
  {
    out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  }
  return out;
}

std::string Item(const std::string& path, size_t i)
{
  return path + "/" + std::to_string(i);
}

std::string FormatNumber(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string TypeName(const Json& j)
{
  return j.is_boolean() ? "a boolean"
    : j.is_null()       ? "null"
    : j.is_object()     ? "an object"
    : j.is_array()      ? "an array"
    : j.is_string()     ? "a string"
                        : "a number";
}

// Integral values are written without a fraction, as vtkSDFSceneIO does.
Json NumberJson(double v)
{
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 9007199254740992.0)
  {
    return Json(static_cast<std::int64_t>(v));
  }
  return Json(v);
}

// A view-up along the view direction leaves the camera's roll undefined.
bool IsAlongView(const double position[3], const double focal[3], const double up[3])
{
  const double d[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
  const double c[3] = { d[1] * up[2] - d[2] * up[1], d[2] * up[0] - d[0] * up[2],
    d[0] * up[1] - d[1] * up[0] };
  const double lc = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  const double ld = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  const double lu = std::sqrt(up[0] * up[0] + up[1] * up[1] + up[2] * up[2]);
  return !(lc > 1e-9 * ld * lu);
}

// Soft shadows alone stay the boolean they always were; with shadow maps, the mode's name.
Json ShadowJson(bool soft, bool maps)
{
  if (!maps)
  {
    return Json(soft);
  }
  return Json(soft ? "both" : "map");
}

Json VectorJson(const double* v, int n)
{
  Json a = Json::array();
  for (int i = 0; i < n; ++i)
  {
    a.push_back(NumberJson(v[i]));
  }
  return a;
}

// A range check on a number and the words that describe it.
struct Range
{
  double Min;
  double Max;
  bool OpenMin;
  bool OpenMax;
  const char* Words;

  bool Contains(double v) const
  {
    return std::isfinite(v) && (OpenMin ? v > Min : v >= Min) && (OpenMax ? v < Max : v <= Max);
  }
};

const double Huge = std::numeric_limits<double>::max();
const Range AnyNumber = { -Huge, Huge, false, false, "a finite number" };
const Range PositiveNumber = { 0.0, Huge, true, false, "a positive number" };
const Range NonNegativeNumber = { 0.0, Huge, false, false, "a non-negative number" };
const Range UnitNumber = { 0.0, 1.0, false, false, "a number in [0, 1]" };
const Range AngleNumber = { 0.0, 180.0, true, true, "an angle in (0, 180) degrees" };
const Range ConeNumber = { 0.0, 180.0, true, false, "an angle in (0, 180] degrees" };
const Range PowerNumber = { 0.0, 128.0, false, false, "a number in [0, 128]" };

// Reads the plain-data sections of a scene into a vtkSDFScene through its public API;
// the first fault is kept in Error with its JSON pointer.
class SceneReader
{
public:
  explicit SceneReader(vtkSDFScene* scene)
    : Scene(scene)
  {
  }

  std::string Error;

  bool Read(const Json& root)
  {
    if (!root.is_object())
    {
      return this->Fail("(root)", "expected a scene object, got " + TypeName(root));
    }
    static const std::vector<std::string> sections = { "sdf", "time", "camera", "lights",
      "material", "coloring", "render", "props" };
    for (auto it = root.begin(); it != root.end(); ++it)
    {
      if (std::find(sections.begin(), sections.end(), it.key()) == sections.end())
      {
        return this->Fail(Member("", it.key()),
          "unknown scene key '" + it.key() +
            "' (expected sdf, time, camera, lights, material, coloring, render or props)");
      }
    }
    double time = 0.0;
    if (root.contains("time") && !this->Number(root["time"], "/time", time, AnyNumber))
    {
      return false;
    }
    if (!root.contains("sdf"))
    {
      return this->Fail("/sdf", "missing: a scene needs an \"sdf\" node");
    }
    vtkSmartPointer<vtkSDFNode> sdf = this->Node(root["sdf"], "/sdf", time);
    if (!sdf)
    {
      return false;
    }
    this->Scene->SetTime(time);
    this->Scene->SetSDF(sdf);
    return this->ReadSection(root, "camera", &SceneReader::ReadCamera) &&
      this->ReadSection(root, "lights", &SceneReader::ReadLights) &&
      this->ReadSection(root, "material", &SceneReader::ReadMaterial) &&
      this->ReadSection(root, "coloring", &SceneReader::ReadColoring) &&
      this->ReadSection(root, "render", &SceneReader::ReadRender) &&
      this->ReadSection(root, "props", &SceneReader::ReadProps);
  }

private:
  vtkSDFScene* Scene;

  bool Fail(const std::string& path, const std::string& message)
  {
    if (this->Error.empty())
    {
      this->Error = path + ": " + message;
    }
    return false;
  }

  using SectionReader = bool (SceneReader::*)(const Json&, const std::string&);
  bool ReadSection(const Json& root, const char* key, SectionReader reader)
  {
    return !root.contains(key) || (this->*reader)(root[key], Member("", key));
  }

  vtkSmartPointer<vtkSDFNode> Node(const Json& j, const std::string& path, double time)
  {
    std::string error;
    vtkSmartPointer<vtkSDFNode> node;
    node.TakeReference(vtkSDFSceneIO::ReadNode(j.dump(), error, path, time));
    if (!node && this->Error.empty())
    {
      this->Error = error; // already prefixed with the node's path
    }
    return node;
  }

  // An object whose keys all are in `allowed`; `what` names it in the error.
  bool Object(const Json& j, const std::string& path, const std::vector<std::string>& allowed,
    const std::string& what)
  {
    if (!j.is_object())
    {
      return this->Fail(path, "expected " + what + " object, got " + TypeName(j));
    }
    for (auto it = j.begin(); it != j.end(); ++it)
    {
      if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
      {
        std::string list;
        for (size_t i = 0; i < allowed.size(); ++i)
        {
          list += (i ? ", " : "") + allowed[i];
        }
        return this->Fail(Member(path, it.key()),
          "unknown key '" + it.key() + "' for " + what + " (expected " + list + ")");
      }
    }
    return true;
  }

  bool Number(const Json& j, const std::string& path, double& v, const Range& range)
  {
    if (!j.is_number())
    {
      return this->Fail(path, std::string("expected ") + range.Words + ", got " + TypeName(j));
    }
    const double x = j.get<double>();
    if (!range.Contains(x))
    {
      return this->Fail(path, std::string("must be ") + range.Words + ", got " + FormatNumber(x));
    }
    v = x;
    return true;
  }

  bool Vector(const Json& j, const std::string& path, double* v, size_t n, const Range& range)
  {
    if (!j.is_array() || j.size() != n)
    {
      return this->Fail(path,
        "expected an array of " + std::to_string(n) + " numbers, got " +
          (j.is_array() ? std::to_string(j.size()) + " items" : TypeName(j)));
    }
    for (size_t i = 0; i < n; ++i)
    {
      if (!this->Number(j[i], Item(path, i), v[i], range))
      {
        return false;
      }
    }
    return true;
  }

  bool Direction(const Json& j, const std::string& path, double v[3])
  {
    if (!this->Vector(j, path, v, 3, AnyNumber))
    {
      return false;
    }
    return (v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0) ||
      this->Fail(path, "must not be the zero vector");
  }

  bool Boolean(const Json& j, const std::string& path, bool& b)
  {
    if (!j.is_boolean())
    {
      return this->Fail(path, "expected true or false, got " + TypeName(j));
    }
    b = j.get<bool>();
    return true;
  }

  // "shadows": true / false (soft shadows on or off), or "off", "soft", "map", "both".
  bool ShadowMode(const Json& j, const std::string& path, bool& soft, bool& maps)
  {
    if (j.is_boolean())
    {
      soft = j.get<bool>();
      maps = false;
      return true;
    }
    const char* const modes[] = { "off", "soft", "map", "both" };
    for (int m = 0; j.is_string() && m < 4; ++m)
    {
      if (j.get<std::string>() == modes[m])
      {
        soft = (m & 1) != 0;
        maps = m >= 2;
        return true;
      }
    }
    return this->Fail(path,
      "expected true, false, \"off\", \"soft\", \"map\" or \"both\", got " +
        (j.is_string() ? "\"" + j.get<std::string>().substr(0, 40) + "\"" : TypeName(j)));
  }

  bool Integer(const Json& j, const std::string& path, int& v, int minimum)
  {
    const std::string words = "an integer >= " + std::to_string(minimum);
    if (!j.is_number())
    {
      return this->Fail(path, "expected " + words + ", got " + TypeName(j));
    }
    const double x = j.get<double>();
    if (!(x == std::floor(x) && x >= minimum && x <= VTK_INT_MAX))
    {
      return this->Fail(path, "must be " + words + ", got " + FormatNumber(x));
    }
    v = static_cast<int>(x);
    return true;
  }

  // One of `names` (index returned in v, plus `offset`).
  bool Choice(const Json& j, const std::string& path, const char* const* names, int count,
    int offset, const std::string& what, int& v)
  {
    std::string list;
    for (int i = 0; i < count; ++i)
    {
      list += std::string(i ? (i + 1 == count ? " or " : ", ") : "") + names[i];
    }
    if (!j.is_string())
    {
      return this->Fail(path, "expected " + what + " string (" + list + "), got " + TypeName(j));
    }
    const std::string s = j.get<std::string>();
    for (int i = 0; i < count; ++i)
    {
      if (s == names[i])
      {
        v = i + offset;
        return true;
      }
    }
    return this->Fail(path, "unknown " + what + " '" + s + "' (expected " + list + ")");
  }

  bool ReadCamera(const Json& j, const std::string& path)
  {
    if (!this->Object(j, path,
          { "position", "focalPoint", "viewUp", "viewAngle", "parallel", "parallelScale" },
          "a camera"))
    {
      return false;
    }
    vtkSDFScene* s = this->Scene;
    double position[3], focal[3], up[3], angle = s->GetCameraViewAngle(),
                                         scale = s->GetCameraParallelScale();
    bool parallel = s->GetCameraParallelProjection();
    s->GetCameraPosition(position);
    s->GetCameraFocalPoint(focal);
    s->GetCameraViewUp(up);
    if ((j.contains("position") &&
          !this->Vector(j["position"], Member(path, "position"), position, 3, AnyNumber)) ||
      (j.contains("focalPoint") &&
        !this->Vector(j["focalPoint"], Member(path, "focalPoint"), focal, 3, AnyNumber)) ||
      (j.contains("viewUp") && !this->Direction(j["viewUp"], Member(path, "viewUp"), up)) ||
      (j.contains("viewAngle") &&
        !this->Number(j["viewAngle"], Member(path, "viewAngle"), angle, AngleNumber)) ||
      (j.contains("parallel") &&
        !this->Boolean(j["parallel"], Member(path, "parallel"), parallel)) ||
      (j.contains("parallelScale") &&
        !this->Number(j["parallelScale"], Member(path, "parallelScale"), scale, PositiveNumber)))
    {
      return false;
    }
    if (position[0] == focal[0] && position[1] == focal[1] && position[2] == focal[2])
    {
      return this->Fail(Member(path, "focalPoint"), "must differ from the camera position");
    }
    if (IsAlongView(position, focal, up))
    {
      return this->Fail(Member(path, "viewUp"),
        "must not be parallel to the view direction (focalPoint - position)");
    }
    s->SetHasCamera(true);
    s->SetCameraPosition(position);
    s->SetCameraFocalPoint(focal);
    s->SetCameraViewUp(up);
    s->SetCameraViewAngle(angle);
    s->SetCameraParallelProjection(parallel);
    if (j.contains("parallelScale"))
    {
      s->SetCameraParallelScale(scale);
    }
    return true;
  }

  bool ReadLights(const Json& j, const std::string& path)
  {
    if (!j.is_array())
    {
      return this->Fail(path, "expected an array of lights, got " + TypeName(j));
    }
    for (size_t i = 0; i < j.size(); ++i)
    {
      const Json& l = j[i];
      const std::string where = Item(path, i);
      if (!this->Object(l, where,
            { "type", "position", "focalPoint", "color", "intensity", "positional", "coneAngle" },
            "a light"))
      {
        return false;
      }
      int type = vtkSDFScene::SCENE_LIGHT;
      if (l.contains("type") &&
        !this->Choice(l["type"], Member(where, "type"), LightTypeNames, 3, 1, "light type", type))
      {
        return false;
      }
      Light d;
      if ((l.contains("position") &&
            !this->Vector(l["position"], Member(where, "position"), d.Position, 3, AnyNumber)) ||
        (l.contains("focalPoint") &&
          !this->Vector(
            l["focalPoint"], Member(where, "focalPoint"), d.FocalPoint, 3, AnyNumber)) ||
        (l.contains("color") &&
          !this->Vector(l["color"], Member(where, "color"), d.Color, 3, UnitNumber)) ||
        (l.contains("intensity") &&
          !this->Number(
            l["intensity"], Member(where, "intensity"), d.Intensity, NonNegativeNumber)) ||
        (l.contains("positional") &&
          !this->Boolean(l["positional"], Member(where, "positional"), d.Positional)) ||
        (l.contains("coneAngle") &&
          !this->Number(l["coneAngle"], Member(where, "coneAngle"), d.ConeAngle, ConeNumber)))
      {
        return false;
      }
      // A headlight follows the camera; the others need a direction.
      if (type != vtkSDFScene::HEADLIGHT && d.Position[0] == d.FocalPoint[0] &&
        d.Position[1] == d.FocalPoint[1] && d.Position[2] == d.FocalPoint[2])
      {
        return this->Fail(Member(where, "focalPoint"), "must differ from the light position");
      }
      vtkSDFScene* s = this->Scene;
      const int k = s->AddLight(type);
      s->SetLightPosition(k, d.Position[0], d.Position[1], d.Position[2]);
      s->SetLightFocalPoint(k, d.FocalPoint[0], d.FocalPoint[1], d.FocalPoint[2]);
      s->SetLightColor(k, d.Color[0], d.Color[1], d.Color[2]);
      s->SetLightIntensity(k, d.Intensity);
      s->SetLightPositional(k, d.Positional);
      s->SetLightConeAngle(k, d.ConeAngle);
    }
    return true;
  }

  bool ReadMaterial(const Json& j, const std::string& path)
  {
    if (!this->Object(j, path,
          { "color", "ambient", "diffuse", "specular", "specularPower", "opacity" }, "a material"))
    {
      return false;
    }
    vtkSDFScene* s = this->Scene;
    double color[3], ambient = s->GetAmbient(), diffuse = s->GetDiffuse(),
                     specular = s->GetSpecular(), power = s->GetSpecularPower(),
                     opacity = s->GetOpacity();
    s->GetMaterialColor(color);
    if ((j.contains("color") &&
          !this->Vector(j["color"], Member(path, "color"), color, 3, UnitNumber)) ||
      (j.contains("ambient") &&
        !this->Number(j["ambient"], Member(path, "ambient"), ambient, UnitNumber)) ||
      (j.contains("diffuse") &&
        !this->Number(j["diffuse"], Member(path, "diffuse"), diffuse, UnitNumber)) ||
      (j.contains("specular") &&
        !this->Number(j["specular"], Member(path, "specular"), specular, UnitNumber)) ||
      (j.contains("specularPower") &&
        !this->Number(j["specularPower"], Member(path, "specularPower"), power, PowerNumber)) ||
      (j.contains("opacity") &&
        !this->Number(j["opacity"], Member(path, "opacity"), opacity, UnitNumber)))
    {
      return false;
    }
    s->SetMaterialColor(color);
    s->SetAmbient(ambient);
    s->SetDiffuse(diffuse);
    s->SetSpecular(specular);
    s->SetSpecularPower(power);
    s->SetOpacity(opacity);
    return true;
  }

  bool ReadColoring(const Json& j, const std::string& path)
  {
    if (!this->Object(j, path, { "mode", "colorSDF", "scalarRange" }, "a coloring"))
    {
      return false;
    }
    vtkSDFScene* s = this->Scene;
    int mode = s->GetColoringMode();
    double range[2];
    s->GetScalarRange(range);
    if ((j.contains("mode") &&
          !this->Choice(
            j["mode"], Member(path, "mode"), ColoringNames, 4, 0, "coloring mode", mode)) ||
      (j.contains("scalarRange") &&
        !this->Vector(j["scalarRange"], Member(path, "scalarRange"), range, 2, AnyNumber)))
    {
      return false;
    }
    if (!(range[0] < range[1]))
    {
      return this->Fail(Member(path, "scalarRange"),
        "the minimum must be below the maximum, got [" + FormatNumber(range[0]) + ", " +
          FormatNumber(range[1]) + "]");
    }
    vtkSmartPointer<vtkSDFNode> colorSDF;
    if (j.contains("colorSDF"))
    {
      colorSDF = this->Node(j["colorSDF"], Member(path, "colorSDF"), s->GetTime());
      if (!colorSDF)
      {
        return false;
      }
    }
    else if (mode == vtkSDFScene::DISTANCE_COLORING)
    {
      return this->Fail(Member(path, "colorSDF"), "\"distance\" coloring needs a colorSDF node");
    }
    s->SetColoringMode(mode);
    s->SetScalarRange(range);
    s->SetColorSDF(colorSDF);
    return true;
  }

  bool ReadRender(const Json& j, const std::string& path)
  {
    if (!this->Object(j, path,
          { "size", "background", "shadows", "ambientOcclusion", "maxSteps", "lightKit", "bounds" },
          "a render"))
    {
      return false;
    }
    vtkSDFScene* s = this->Scene;
    int size[2];
    s->GetSize(size);
    double background[3];
    s->GetBackground(background);
    bool shadows = s->GetShadows(), maps = s->GetShadowMaps();
    bool occlusion = s->GetAmbientOcclusion(), kit = s->GetLightKit();
    int steps = s->GetMaxSteps();
    if (j.contains("size"))
    {
      const Json& v = j["size"];
      if (!v.is_array() || v.size() != 2)
      {
        return this->Fail(Member(path, "size"),
          "expected an array of 2 integers [width, height], got " +
            (v.is_array() ? std::to_string(v.size()) + " items" : TypeName(v)));
      }
      for (size_t i = 0; i < 2; ++i)
      {
        if (!this->Integer(v[i], Item(Member(path, "size"), i), size[i], 1))
        {
          return false;
        }
      }
    }
    if ((j.contains("background") &&
          !this->Vector(j["background"], Member(path, "background"), background, 3, UnitNumber)) ||
      (j.contains("shadows") &&
        !this->ShadowMode(j["shadows"], Member(path, "shadows"), shadows, maps)) ||
      (j.contains("ambientOcclusion") &&
        !this->Boolean(j["ambientOcclusion"], Member(path, "ambientOcclusion"), occlusion)) ||
      (j.contains("lightKit") && !this->Boolean(j["lightKit"], Member(path, "lightKit"), kit)) ||
      (j.contains("maxSteps") && !this->Integer(j["maxSteps"], Member(path, "maxSteps"), steps, 1)))
    {
      return false;
    }
    s->SetSize(size);
    s->SetBackground(background);
    double bounds[6];
    s->GetRenderBounds(bounds);
    if (j.contains("bounds"))
    {
      if (!this->Vector(j["bounds"], Member(path, "bounds"), bounds, 6, AnyNumber))
      {
        return false;
      }
      if (!(bounds[0] < bounds[1] && bounds[2] < bounds[3] && bounds[4] < bounds[5]))
      {
        return this->Fail(Member(path, "bounds"),
          "must be [xmin, xmax, ymin, ymax, zmin, zmax] with each min below its max");
      }
    }
    s->SetRenderBounds(bounds);
    s->SetShadows(shadows);
    s->SetShadowMaps(maps);
    s->SetAmbientOcclusion(occlusion);
    s->SetLightKit(kit);
    s->SetMaxSteps(steps);
    return true;
  }

  bool ReadProps(const Json& j, const std::string& path)
  {
    if (!j.is_array())
    {
      return this->Fail(path, "expected an array of props, got " + TypeName(j));
    }
    for (size_t i = 0; i < j.size(); ++i)
    {
      if (!this->ReadProp(j[i], Item(path, i)))
      {
        return false;
      }
    }
    return true;
  }

  bool ReadProp(const Json& p, const std::string& where)
  {
    if (!p.is_object())
    {
      return this->Fail(where, "expected a prop object, got " + TypeName(p));
    }
    if (!p.contains("type"))
    {
      return this->Fail(where, "missing prop \"type\"");
    }
    int type = 0;
    if (!this->Choice(p["type"], Member(where, "type"), PropTypeNames, 5, 0, "prop type", type))
    {
      return false;
    }
    const std::string what = std::string("a ") + PropTypeNames[type] + " prop";
    static const std::vector<std::string> keys[] = {
      { "type", "center", "normal", "size", "resolution", "color", "opacity" },
      { "type", "center", "radius", "resolution", "color", "opacity" },
      { "type", "center", "size", "color", "opacity" },
      { "type", "center", "radius", "height", "normal", "resolution", "color", "opacity" },
      { "type", "path", "color", "opacity" },
    };
    if (!this->Object(p, where, keys[type], what))
    {
      return false;
    }
    vtkSDFScene* s = this->Scene;
    const int k = s->AddProp(type);
    double center[3], normal[3], size[3], color[3];
    double radius = s->GetPropRadius(k), height = s->GetPropHeight(k),
           opacity = s->GetPropOpacity(k);
    int resolution = s->GetPropResolution(k);
    s->GetPropCenter(k, center);
    s->GetPropNormal(k, normal);
    s->GetPropSize(k, size);
    s->GetPropColor(k, color);
    const size_t sizeItems = type == vtkSDFScene::PLANE_PROP ? 2 : 3;
    const int minResolution = type == vtkSDFScene::PLANE_PROP ? 1 : 3;
    if ((p.contains("center") &&
          !this->Vector(p["center"], Member(where, "center"), center, 3, AnyNumber)) ||
      (p.contains("normal") && !this->Direction(p["normal"], Member(where, "normal"), normal)) ||
      (p.contains("size") &&
        !this->Vector(p["size"], Member(where, "size"), size, sizeItems, PositiveNumber)) ||
      (p.contains("radius") &&
        !this->Number(p["radius"], Member(where, "radius"), radius, PositiveNumber)) ||
      (p.contains("height") &&
        !this->Number(p["height"], Member(where, "height"), height, PositiveNumber)) ||
      (p.contains("resolution") &&
        !this->Integer(p["resolution"], Member(where, "resolution"), resolution, minResolution)) ||
      (p.contains("color") &&
        !this->Vector(p["color"], Member(where, "color"), color, 3, UnitNumber)) ||
      (p.contains("opacity") &&
        !this->Number(p["opacity"], Member(where, "opacity"), opacity, UnitNumber)))
    {
      return false;
    }
    if (type == vtkSDFScene::FILE_PROP)
    {
      if (!p.contains("path"))
      {
        return this->Fail(Member(where, "path"), "missing: a file prop needs a path");
      }
      if (!p["path"].is_string() || p["path"].get<std::string>().empty())
      {
        return this->Fail(
          Member(where, "path"), "expected a file name, got " + TypeName(p["path"]));
      }
      s->SetPropPath(k, p["path"].get<std::string>().c_str());
    }
    s->SetPropCenter(k, center[0], center[1], center[2]);
    s->SetPropNormal(k, normal[0], normal[1], normal[2]);
    s->SetPropSize(k, size[0], size[1], size[2]);
    s->SetPropRadius(k, radius);
    s->SetPropHeight(k, height);
    s->SetPropResolution(k, resolution);
    s->SetPropColor(k, color[0], color[1], color[2]);
    s->SetPropOpacity(k, opacity);
    return true;
  }
};

// Parses scene text into `scene` (a fresh one); false and `error` on failure.
bool ParseScene(const std::string& text, vtkSDFScene* scene, std::string& error)
{
  Json root;
  try
  {
    root = Json::parse(text);
  }
  catch (const Json::parse_error& e)
  {
    std::string what = e.what();
    const size_t start = what.find("] ");
    error = "invalid JSON at byte " + std::to_string(e.byte) + ": " +
      (start == std::string::npos ? what : what.substr(start + 2));
    return false;
  }
  catch (const Json::exception& e)
  {
    std::string what = e.what();
    const size_t start = what.find("] ");
    error = "invalid JSON: " + (start == std::string::npos ? what : what.substr(start + 2));
    return false;
  }
  try
  {
    SceneReader reader(scene);
    if (!reader.Read(root))
    {
      error = reader.Error;
      return false;
    }
  }
  catch (const std::exception& e)
  {
    // Types are checked before every access; this only guards against the unforeseen.
    error = std::string("(root): ") + e.what();
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
vtkSDFScene::vtkSDFScene()
  : Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkSDFScene::~vtkSDFScene()
{
  this->SetSDF(nullptr);
  this->SetColorSDF(nullptr);
}

//------------------------------------------------------------------------------
bool vtkSDFScene::Fail(const std::string& message)
{
  this->Internal->LastError = message;
  vtkErrorMacro(<< message);
  return false;
}

const char* vtkSDFScene::GetLastError()
{
  return this->Internal->LastError.c_str();
}

//------------------------------------------------------------------------------
bool vtkSDFScene::ReadFromString(const std::string& json)
{
  vtkNew<vtkSDFScene> scene;
  scene->SetBaseDirectory(this->GetBaseDirectory());
  std::string error;
  if (!ParseScene(json, scene, error))
  {
    return this->Fail(error);
  }
  this->ShallowCopy(scene);
  this->Internal->LastError.clear();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFScene::ReadFromFile(const char* path)
{
  namespace fs = std::filesystem;
  if (!path || !*path)
  {
    return this->Fail("ReadFromFile: no file name given");
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    return this->Fail(std::string(path) + ": is a directory, not a scene file");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf()))
  {
    // An empty file also lands here (nothing was extracted); report it as such.
    if (in && in.peek() == std::ifstream::traits_type::eof())
    {
      return this->Fail(std::string(path) + ": the file is empty");
    }
    return this->Fail(std::string(path) + ": cannot read the scene file");
  }
  vtkNew<vtkSDFScene> scene;
  fs::path directory = fs::absolute(fs::path(path), ec).parent_path();
  scene->SetBaseDirectory(
    (ec ? fs::path(path).parent_path() : directory).lexically_normal().string().c_str());
  std::string error;
  if (!ParseScene(text.str(), scene, error))
  {
    return this->Fail(std::string(path) + ": " + error);
  }
  this->ShallowCopy(scene);
  this->Internal->LastError.clear();
  return true;
}

//------------------------------------------------------------------------------
std::string vtkSDFScene::WriteToString()
{
  Json root = Json::object();
  if (this->SDF)
  {
    root["sdf"] = Json::parse(vtkSDFSceneIO::WriteNode(this->SDF));
  }
  root["time"] = NumberJson(this->Time);
  if (this->HasCamera)
  {
    root["camera"] = { { "position", VectorJson(this->CameraPosition, 3) },
      { "focalPoint", VectorJson(this->CameraFocalPoint, 3) },
      { "viewUp", VectorJson(this->CameraViewUp, 3) },
      { "viewAngle", NumberJson(this->CameraViewAngle) },
      { "parallel", this->CameraParallelProjection } };
    if (this->HasCameraParallelScale || this->CameraParallelProjection)
    {
      root["camera"]["parallelScale"] = NumberJson(this->CameraParallelScale);
    }
  }
  if (!this->Internal->Lights.empty())
  {
    Json lights = Json::array();
    for (const Light& l : this->Internal->Lights)
    {
      Json o = Json::object();
      o["type"] = GetLightTypeAsString(l.Type);
      // A headlight sits at the camera: position, direction and cone do not apply.
      if (l.Type != HEADLIGHT)
      {
        o["position"] = VectorJson(l.Position, 3);
        o["focalPoint"] = VectorJson(l.FocalPoint, 3);
      }
      o["color"] = VectorJson(l.Color, 3);
      o["intensity"] = NumberJson(l.Intensity);
      if (l.Type != HEADLIGHT)
      {
        o["positional"] = l.Positional;
        o["coneAngle"] = NumberJson(l.ConeAngle);
      }
      lights.push_back(o);
    }
    root["lights"] = lights;
  }
  root["material"] = { { "color", VectorJson(this->MaterialColor, 3) },
    { "ambient", NumberJson(this->Ambient) }, { "diffuse", NumberJson(this->Diffuse) },
    { "specular", NumberJson(this->Specular) },
    { "specularPower", NumberJson(this->SpecularPower) },
    { "opacity", NumberJson(this->Opacity) } };
  Json coloring = Json::object();
  coloring["mode"] = GetColoringModeAsString(this->ColoringMode);
  if (this->ColorSDF)
  {
    coloring["colorSDF"] = Json::parse(vtkSDFSceneIO::WriteNode(this->ColorSDF));
  }
  coloring["scalarRange"] = VectorJson(this->ScalarRange, 2);
  root["coloring"] = coloring;
  root["render"] = { { "size", Json::array({ this->Size[0], this->Size[1] }) },
    { "background", VectorJson(this->Background, 3) },
    { "shadows", ShadowJson(this->Shadows, this->ShadowMaps) },
    { "ambientOcclusion", this->AmbientOcclusion }, { "maxSteps", this->MaxSteps },
    { "lightKit", this->LightKit } };
  if (this->RenderBounds[0] <= this->RenderBounds[1])
  {
    root["render"]["bounds"] = VectorJson(this->RenderBounds, 6);
  }
  if (!this->Internal->Props.empty())
  {
    Json props = Json::array();
    for (const Prop& p : this->Internal->Props)
    {
      Json o = Json::object();
      o["type"] = GetPropTypeAsString(p.Type);
      switch (p.Type)
      {
        case PLANE_PROP:
          o["center"] = VectorJson(p.Center, 3);
          o["normal"] = VectorJson(p.Normal, 3);
          o["size"] = VectorJson(p.Size, 2);
          o["resolution"] = p.Resolution;
          break;
        case SPHERE_PROP:
          o["center"] = VectorJson(p.Center, 3);
          o["radius"] = NumberJson(p.Radius);
          o["resolution"] = p.Resolution;
          break;
        case CUBE_PROP:
          o["center"] = VectorJson(p.Center, 3);
          o["size"] = VectorJson(p.Size, 3);
          break;
        case CYLINDER_PROP:
          o["center"] = VectorJson(p.Center, 3);
          o["radius"] = NumberJson(p.Radius);
          o["height"] = NumberJson(p.Height);
          o["normal"] = VectorJson(p.Normal, 3);
          o["resolution"] = p.Resolution;
          break;
        default:
          o["path"] = p.Path;
          break;
      }
      o["color"] = VectorJson(p.Color, 3);
      o["opacity"] = NumberJson(p.Opacity);
      props.push_back(o);
    }
    root["props"] = props;
  }
  return vtkSDFSceneIO::FormatJSON(root.dump(-1, ' ', false, Json::error_handler_t::replace));
}

//------------------------------------------------------------------------------
bool vtkSDFScene::WriteToFile(const char* path)
{
  namespace fs = std::filesystem;
  if (!path || !*path)
  {
    return this->Fail("WriteToFile: no file name given");
  }
  if (!this->SDF)
  {
    return this->Fail(std::string(path) + ": the scene has no sdf node; nothing written");
  }
  const std::string text = this->WriteToString();
  // The temporary file sits beside the target so that the rename stays on one file
  // system and is atomic: readers see the old file or the new one, never a part.
  static std::atomic<unsigned> counter{ 0 };
  std::ostringstream suffix;
  suffix << ".tmp-" << std::hex
         << static_cast<unsigned long long>(
              std::chrono::steady_clock::now().time_since_epoch().count())
         << "-" << counter++;
  const fs::path target(path);
  fs::path temp = target;
  temp += suffix.str();
  std::error_code ec;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
    {
      return this->Fail(std::string(path) + ": cannot create a file in its directory");
    }
    out << text;
    out.close();
    if (out.fail())
    {
      fs::remove(temp, ec);
      return this->Fail(std::string(path) + ": writing failed; the file is unchanged");
    }
  }
  fs::rename(temp, target, ec);
  if (ec)
  {
    const std::string reason = ec.message();
    fs::remove(temp, ec);
    return this->Fail(std::string(path) + ": cannot replace the file: " + reason);
  }
  this->Internal->LastError.clear();
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFScene::ShallowCopy(vtkSDFScene* other)
{
  if (!other || other == this)
  {
    return;
  }
  this->Time = other->Time;
  this->SetSDF(other->SDF);
  this->SetColorSDF(other->ColorSDF);
  this->BaseDirectory = other->BaseDirectory;
  this->HasCamera = other->HasCamera;
  std::copy(other->CameraPosition, other->CameraPosition + 3, this->CameraPosition);
  std::copy(other->CameraFocalPoint, other->CameraFocalPoint + 3, this->CameraFocalPoint);
  std::copy(other->CameraViewUp, other->CameraViewUp + 3, this->CameraViewUp);
  this->CameraViewAngle = other->CameraViewAngle;
  this->CameraParallelProjection = other->CameraParallelProjection;
  this->CameraParallelScale = other->CameraParallelScale;
  this->HasCameraParallelScale = other->HasCameraParallelScale;
  this->LightKit = other->LightKit;
  std::copy(other->MaterialColor, other->MaterialColor + 3, this->MaterialColor);
  this->Ambient = other->Ambient;
  this->Diffuse = other->Diffuse;
  this->Specular = other->Specular;
  this->SpecularPower = other->SpecularPower;
  this->Opacity = other->Opacity;
  this->ColoringMode = other->ColoringMode;
  std::copy(other->ScalarRange, other->ScalarRange + 2, this->ScalarRange);
  std::copy(other->Size, other->Size + 2, this->Size);
  std::copy(other->Background, other->Background + 3, this->Background);
  this->Shadows = other->Shadows;
  this->ShadowMaps = other->ShadowMaps;
  std::copy(other->RenderBounds, other->RenderBounds + 6, this->RenderBounds);
  this->AmbientOcclusion = other->AmbientOcclusion;
  this->MaxSteps = other->MaxSteps;
  this->Internal->Lights = other->Internal->Lights;
  this->Internal->Props = other->Internal->Props;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFScene::SetSDF(vtkSDFNode* node)
{
  if (node == this->SDF)
  {
    return;
  }
  vtkSDFNode* old = this->SDF;
  this->SDF = node;
  if (node)
  {
    node->Register(this);
    node->SetTime(this->Time);
  }
  if (old)
  {
    old->UnRegister(this);
  }
  this->Modified();
}

void vtkSDFScene::SetColorSDF(vtkSDFNode* node)
{
  if (node == this->ColorSDF)
  {
    return;
  }
  vtkSDFNode* old = this->ColorSDF;
  this->ColorSDF = node;
  if (node)
  {
    node->Register(this);
    node->SetTime(this->Time);
  }
  if (old)
  {
    old->UnRegister(this);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFScene::SetTime(double t)
{
  if (this->SDF)
  {
    this->SDF->SetTime(t);
  }
  if (this->ColorSDF)
  {
    this->ColorSDF->SetTime(t);
  }
  if (this->Time != t)
  {
    this->Time = t;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
const char* vtkSDFScene::GetLightTypeAsString(int type)
{
  return (type >= HEADLIGHT && type <= SCENE_LIGHT) ? LightTypeNames[type - 1] : "unknown";
}

const char* vtkSDFScene::GetColoringModeAsString(int mode)
{
  return (mode >= SOLID_COLORING && mode <= DISTANCE_COLORING) ? ColoringNames[mode] : "unknown";
}

const char* vtkSDFScene::GetPropTypeAsString(int type)
{
  return (type >= PLANE_PROP && type <= FILE_PROP) ? PropTypeNames[type] : "unknown";
}

//------------------------------------------------------------------------------
// Lights. Each accessor checks the index (VTK_LIGHT/ VTK_PROP helpers below).
#define SDF_LIGHT_OR(i, ret)                                                                       \
  if ((i) < 0 || (i) >= this->GetNumberOfLights())                                                 \
  {                                                                                                \
    vtkErrorMacro(<< "no light " << (i) << " (the scene has " << this->GetNumberOfLights()         \
                  << ")");                                                                         \
    return ret;                                                                                    \
  }                                                                                                \
  Light& light = this->Internal->Lights[static_cast<size_t>(i)]

#define SDF_PROP_OR(i, ret)                                                                        \
  if ((i) < 0 || (i) >= this->GetNumberOfProps())                                                  \
  {                                                                                                \
    vtkErrorMacro(<< "no prop " << (i) << " (the scene has " << this->GetNumberOfProps() << ")");  \
    return ret;                                                                                    \
  }                                                                                                \
  Prop& prop = this->Internal->Props[static_cast<size_t>(i)]

int vtkSDFScene::AddLight(int type)
{
  if (type < HEADLIGHT || type > SCENE_LIGHT)
  {
    vtkErrorMacro(<< "unknown light type " << type);
    return -1;
  }
  Light l;
  l.Type = type;
  this->Internal->Lights.push_back(l);
  this->Modified();
  return this->GetNumberOfLights() - 1;
}

void vtkSDFScene::RemoveAllLights()
{
  if (!this->Internal->Lights.empty())
  {
    this->Internal->Lights.clear();
    this->Modified();
  }
}

int vtkSDFScene::GetNumberOfLights()
{
  return static_cast<int>(this->Internal->Lights.size());
}

int vtkSDFScene::GetLightType(int i)
{
  SDF_LIGHT_OR(i, SCENE_LIGHT);
  return light.Type;
}

void vtkSDFScene::SetLightType(int i, int type)
{
  SDF_LIGHT_OR(i, );
  if (type < HEADLIGHT || type > SCENE_LIGHT)
  {
    vtkErrorMacro(<< "unknown light type " << type);
    return;
  }
  light.Type = type;
  this->Modified();
}

void vtkSDFScene::GetLightPosition(int i, double p[3])
{
  SDF_LIGHT_OR(i, );
  std::copy(light.Position, light.Position + 3, p);
}

void vtkSDFScene::SetLightPosition(int i, double x, double y, double z)
{
  SDF_LIGHT_OR(i, );
  light.Position[0] = x;
  light.Position[1] = y;
  light.Position[2] = z;
  this->Modified();
}

void vtkSDFScene::GetLightFocalPoint(int i, double p[3])
{
  SDF_LIGHT_OR(i, );
  std::copy(light.FocalPoint, light.FocalPoint + 3, p);
}

void vtkSDFScene::SetLightFocalPoint(int i, double x, double y, double z)
{
  SDF_LIGHT_OR(i, );
  light.FocalPoint[0] = x;
  light.FocalPoint[1] = y;
  light.FocalPoint[2] = z;
  this->Modified();
}

void vtkSDFScene::GetLightColor(int i, double c[3])
{
  SDF_LIGHT_OR(i, );
  std::copy(light.Color, light.Color + 3, c);
}

void vtkSDFScene::SetLightColor(int i, double r, double g, double b)
{
  SDF_LIGHT_OR(i, );
  light.Color[0] = r;
  light.Color[1] = g;
  light.Color[2] = b;
  this->Modified();
}

double vtkSDFScene::GetLightIntensity(int i)
{
  SDF_LIGHT_OR(i, 0.0);
  return light.Intensity;
}

void vtkSDFScene::SetLightIntensity(int i, double v)
{
  SDF_LIGHT_OR(i, );
  light.Intensity = v;
  this->Modified();
}

bool vtkSDFScene::GetLightPositional(int i)
{
  SDF_LIGHT_OR(i, false);
  return light.Positional;
}

void vtkSDFScene::SetLightPositional(int i, bool v)
{
  SDF_LIGHT_OR(i, );
  light.Positional = v;
  this->Modified();
}

double vtkSDFScene::GetLightConeAngle(int i)
{
  SDF_LIGHT_OR(i, 0.0);
  return light.ConeAngle;
}

void vtkSDFScene::SetLightConeAngle(int i, double v)
{
  SDF_LIGHT_OR(i, );
  light.ConeAngle = v;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkSDFScene::AddProp(int type)
{
  if (type < PLANE_PROP || type > FILE_PROP)
  {
    vtkErrorMacro(<< "unknown prop type " << type);
    return -1;
  }
  Prop p;
  p.Type = type;
  // Per-type defaults: a unit plane of one quad, smooth spheres and cylinders.
  p.Resolution = type == PLANE_PROP ? 1 : 32;
  this->Internal->Props.push_back(p);
  this->Modified();
  return this->GetNumberOfProps() - 1;
}

void vtkSDFScene::RemoveAllProps()
{
  if (!this->Internal->Props.empty())
  {
    this->Internal->Props.clear();
    this->Modified();
  }
}

int vtkSDFScene::GetNumberOfProps()
{
  return static_cast<int>(this->Internal->Props.size());
}

int vtkSDFScene::GetPropType(int i)
{
  SDF_PROP_OR(i, -1);
  return prop.Type;
}

void vtkSDFScene::GetPropCenter(int i, double c[3])
{
  SDF_PROP_OR(i, );
  std::copy(prop.Center, prop.Center + 3, c);
}

void vtkSDFScene::SetPropCenter(int i, double x, double y, double z)
{
  SDF_PROP_OR(i, );
  prop.Center[0] = x;
  prop.Center[1] = y;
  prop.Center[2] = z;
  this->Modified();
}

void vtkSDFScene::GetPropNormal(int i, double n[3])
{
  SDF_PROP_OR(i, );
  std::copy(prop.Normal, prop.Normal + 3, n);
}

void vtkSDFScene::SetPropNormal(int i, double x, double y, double z)
{
  SDF_PROP_OR(i, );
  prop.Normal[0] = x;
  prop.Normal[1] = y;
  prop.Normal[2] = z;
  this->Modified();
}

void vtkSDFScene::GetPropSize(int i, double s[3])
{
  SDF_PROP_OR(i, );
  std::copy(prop.Size, prop.Size + 3, s);
}

void vtkSDFScene::SetPropSize(int i, double x, double y, double z)
{
  SDF_PROP_OR(i, );
  prop.Size[0] = x;
  prop.Size[1] = y;
  prop.Size[2] = z;
  this->Modified();
}

double vtkSDFScene::GetPropRadius(int i)
{
  SDF_PROP_OR(i, 0.0);
  return prop.Radius;
}

void vtkSDFScene::SetPropRadius(int i, double v)
{
  SDF_PROP_OR(i, );
  prop.Radius = v;
  this->Modified();
}

double vtkSDFScene::GetPropHeight(int i)
{
  SDF_PROP_OR(i, 0.0);
  return prop.Height;
}

void vtkSDFScene::SetPropHeight(int i, double v)
{
  SDF_PROP_OR(i, );
  prop.Height = v;
  this->Modified();
}

int vtkSDFScene::GetPropResolution(int i)
{
  SDF_PROP_OR(i, 0);
  return prop.Resolution;
}

void vtkSDFScene::SetPropResolution(int i, int v)
{
  SDF_PROP_OR(i, );
  prop.Resolution = v;
  this->Modified();
}

const char* vtkSDFScene::GetPropPath(int i)
{
  SDF_PROP_OR(i, "");
  return prop.Path.c_str();
}

void vtkSDFScene::SetPropPath(int i, const char* path)
{
  SDF_PROP_OR(i, );
  prop.Path = path ? path : "";
  this->Modified();
}

std::string vtkSDFScene::GetPropFullPath(int i)
{
  SDF_PROP_OR(i, std::string());
  const std::filesystem::path p(prop.Path);
  if (p.empty() || p.is_absolute() || this->BaseDirectory.empty())
  {
    return prop.Path;
  }
  return (std::filesystem::path(this->BaseDirectory) / p).lexically_normal().string();
}

void vtkSDFScene::GetPropColor(int i, double c[3])
{
  SDF_PROP_OR(i, );
  std::copy(prop.Color, prop.Color + 3, c);
}

void vtkSDFScene::SetPropColor(int i, double r, double g, double b)
{
  SDF_PROP_OR(i, );
  prop.Color[0] = r;
  prop.Color[1] = g;
  prop.Color[2] = b;
  this->Modified();
}

double vtkSDFScene::GetPropOpacity(int i)
{
  SDF_PROP_OR(i, 0.0);
  return prop.Opacity;
}

void vtkSDFScene::SetPropOpacity(int i, double v)
{
  SDF_PROP_OR(i, );
  prop.Opacity = v;
  this->Modified();
}

#undef SDF_LIGHT_OR
#undef SDF_PROP_OR

//------------------------------------------------------------------------------
void vtkSDFScene::SetCameraParallelScale(double scale)
{
  if (scale != this->CameraParallelScale || !this->HasCameraParallelScale)
  {
    this->CameraParallelScale = scale;
    this->HasCameraParallelScale = true;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkSDFScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto v3 = [](const double* v)
  {
    std::ostringstream s;
    s << v[0] << ", " << v[1] << ", " << v[2];
    return s.str();
  };
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "BaseDirectory: " << this->BaseDirectory << "\n";
  os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";
  os << indent << "HasCamera: " << this->HasCamera << "\n";
  if (this->HasCamera)
  {
    os << indent << "CameraPosition: " << v3(this->CameraPosition) << "\n";
    os << indent << "CameraFocalPoint: " << v3(this->CameraFocalPoint) << "\n";
    os << indent << "CameraViewUp: " << v3(this->CameraViewUp) << "\n";
    os << indent << "CameraViewAngle: " << this->CameraViewAngle << "\n";
    os << indent << "CameraParallelProjection: " << this->CameraParallelProjection << "\n";
    os << indent << "CameraParallelScale: " << this->CameraParallelScale << "\n";
  }
  os << indent << "LightKit: " << this->LightKit << "\n";
  os << indent << "Lights: " << this->Internal->Lights.size() << "\n";
  for (const Light& l : this->Internal->Lights)
  {
    os << indent.GetNextIndent() << GetLightTypeAsString(l.Type) << " at " << v3(l.Position)
       << " towards " << v3(l.FocalPoint) << ", color " << v3(l.Color) << ", intensity "
       << l.Intensity << (l.Positional ? ", positional" : "") << ", cone " << l.ConeAngle << "\n";
  }
  os << indent << "MaterialColor: " << v3(this->MaterialColor) << "\n";
  os << indent << "Ambient: " << this->Ambient << "\n";
  os << indent << "Diffuse: " << this->Diffuse << "\n";
  os << indent << "Specular: " << this->Specular << "\n";
  os << indent << "SpecularPower: " << this->SpecularPower << "\n";
  os << indent << "Opacity: " << this->Opacity << "\n";
  os << indent << "ColoringMode: " << GetColoringModeAsString(this->ColoringMode) << "\n";
  os << indent << "ColorSDF: " << (this->ColorSDF ? this->ColorSDF->GetNodeType() : "(none)")
     << "\n";
  os << indent << "ScalarRange: " << this->ScalarRange[0] << ", " << this->ScalarRange[1] << "\n";
  os << indent << "Size: " << this->Size[0] << " x " << this->Size[1] << "\n";
  os << indent << "Background: " << v3(this->Background) << "\n";
  os << indent << "Shadows: " << this->Shadows << "\n";
  os << indent << "ShadowMaps: " << this->ShadowMaps << "\n";
  os << indent << "AmbientOcclusion: " << this->AmbientOcclusion << "\n";
  os << indent << "MaxSteps: " << this->MaxSteps << "\n";
  os << indent << "Props: " << this->Internal->Props.size() << "\n";
  for (const Prop& p : this->Internal->Props)
  {
    os << indent.GetNextIndent() << GetPropTypeAsString(p.Type) << " at " << v3(p.Center)
       << (p.Path.empty() ? "" : " from " + p.Path) << ", color " << v3(p.Color) << ", opacity "
       << p.Opacity << "\n";
  }
  os << indent << "LastError: " << this->Internal->LastError << "\n";
}
