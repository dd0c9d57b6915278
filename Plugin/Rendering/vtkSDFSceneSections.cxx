#include "vtkSDFSceneSections.h"

#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkInformationStringKey.h"
#include "vtkLight.h"
#include "vtkMath.h"
#include "vtkProperty.h"
#include "vtkSDFMapper.h"
#include "vtkSDFSceneImporter.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace vtkSDFSceneFields
{
namespace
{
bool Same3(const Value& a, const Value& b)
{
  return a.Numbers[0] == b.Numbers[0] && a.Numbers[1] == b.Numbers[1] &&
    a.Numbers[2] == b.Numbers[2];
}

bool Fault(std::string& key, std::string& message, const char* k, const std::string& m)
{
  key = k;
  message = m;
  return false;
}

// A view-up along the view direction leaves the camera's roll undefined.
bool IsAlongView(const double position[3], const double focal[3], const double up[3])
{
  const double d[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
  double c[3];
  vtkMath::Cross(d, up, c);
  return !(vtkMath::Norm(c) > 1e-9 * vtkMath::Norm(d) * vtkMath::Norm(up));
}

// Whether the scene the camera was imported from gave its parallel scale: written back
// then, so that `sdftrace render --parallel` of the written scene frames the same.
bool GaveParallelScale(vtkCamera& c)
{
  vtkInformation* info = c.GetInformation();
  if (!info || !info->Has(vtkSDFSceneImporter::DESCRIPTION()))
  {
    return false;
  }
  const Json given = Json::parse(info->Get(vtkSDFSceneImporter::DESCRIPTION()), nullptr, false);
  return given.is_object() && given.contains("parallelScale");
}

bool IsHeadlight(vtkLight& l)
{
  return l.GetLightType() == VTK_LIGHT_TYPE_HEADLIGHT;
}

// A field bound to a member of PropParameters.
Field<PropParameters> VectorMember(Spec spec, double (PropParameters::*m)[3])
{
  return { spec,
    [m](PropParameters& p, const Value& v) { std::copy(v.Numbers, v.Numbers + 3, p.*m); },
    [m](PropParameters& p) { return Numbers(p.*m, 3); } };
}

Field<PropParameters> NumberMember(Spec spec, double PropParameters::*m)
{
  return { spec, [m](PropParameters& p, const Value& v) { p.*m = v.Numbers[0]; },
    [m](PropParameters& p) { return Number(p.*m); } };
}

Field<PropParameters> ResolutionField(int minimum)
{
  return { IntegerSpec("resolution", minimum),
    [](PropParameters& p, const Value& v) { p.Resolution = static_cast<int>(v.Numbers[0]); },
    [](PropParameters& p) { return Number(p.Resolution); } };
}

Field<PropParameters> TypeField()
{
  return { ExternalSpec("type"), nullptr, nullptr };
}

// Every prop ends with its colour and opacity.
std::vector<Field<PropParameters>> WithLook(std::vector<Field<PropParameters>> fields)
{
  fields.push_back(VectorMember(VectorSpec("color", 3, UnitNumber), &PropParameters::Color));
  fields.push_back(NumberMember(NumberSpec("opacity", UnitNumber), &PropParameters::Opacity));
  return fields;
}

Field<PropParameters> CenterField()
{
  return VectorMember(VectorSpec("center", 3, AnyNumber), &PropParameters::Center);
}

Field<PropParameters> NormalField()
{
  return VectorMember(DirectionSpec("normal"), &PropParameters::Normal);
}

Field<PropParameters> RadiusField()
{
  return NumberMember(NumberSpec("radius", PositiveNumber), &PropParameters::Radius);
}

Field<PropParameters> SizeField(int count)
{
  return { VectorSpec("size", count, PositiveNumber),
    [count](PropParameters& p, const Value& v) { std::copy(v.Numbers, v.Numbers + count, p.Size); },
    [count](PropParameters& p) { return Numbers(p.Size, count); } };
}
}

//------------------------------------------------------------------------------
const Section<vtkCamera>& CameraSection()
{
  static const Section<vtkCamera> section = { "a camera",
    {
      { VectorSpec("position", 3, AnyNumber),
        [](vtkCamera& c, const Value& v) { c.SetPosition(v.Numbers); },
        [](vtkCamera& c) { return Numbers(c.GetPosition(), 3); } },
      { VectorSpec("focalPoint", 3, AnyNumber),
        [](vtkCamera& c, const Value& v) { c.SetFocalPoint(v.Numbers); },
        [](vtkCamera& c) { return Numbers(c.GetFocalPoint(), 3); } },
      { DirectionSpec("viewUp"), [](vtkCamera& c, const Value& v) { c.SetViewUp(v.Numbers); },
        [](vtkCamera& c) { return Numbers(c.GetViewUp(), 3); } },
      { NumberSpec("viewAngle", AngleNumber),
        [](vtkCamera& c, const Value& v) { c.SetViewAngle(v.Numbers[0]); },
        [](vtkCamera& c) { return Number(c.GetViewAngle()); } },
      { BooleanSpec("parallel"),
        [](vtkCamera& c, const Value& v) { c.SetParallelProjection(v.Flag); },
        [](vtkCamera& c) { return Flag(c.GetParallelProjection() != 0); } },
      { NumberSpec("parallelScale", PositiveNumber),
        [](vtkCamera& c, const Value& v) { c.SetParallelScale(v.Numbers[0]); },
        [](vtkCamera& c) { return Number(c.GetParallelScale()); },
        [](vtkCamera& c) { return c.GetParallelProjection() || GaveParallelScale(c); } },
    },
    [](const Values& v, std::string& key, std::string& message)
    {
      const Value& p = v.at("position");
      const Value& f = v.at("focalPoint");
      if (Same3(p, f))
      {
        return Fault(key, message, "focalPoint", "must differ from the camera position");
      }
      return !IsAlongView(p.Numbers, f.Numbers, v.at("viewUp").Numbers) ||
        Fault(key, message, "viewUp",
          "must not be parallel to the view direction (focalPoint - position)");
    } };
  return section;
}

//------------------------------------------------------------------------------
const Section<vtkLight>& LightSection()
{
  // A headlight sits at the camera: position, direction and cone do not apply.
  auto notHeadlight = [](vtkLight& l) { return !IsHeadlight(l); };
  static const Section<vtkLight> section = { "a light",
    {
      { ChoiceSpec("type", "light type", { "headlight", "camera", "scene" }, 1),
        [](vtkLight& l, const Value& v) { l.SetLightType(v.Index); },
        [](vtkLight& l) { return Index(l.GetLightType()); } },
      { VectorSpec("position", 3, AnyNumber),
        [](vtkLight& l, const Value& v) { l.SetPosition(v.Numbers); },
        [](vtkLight& l) { return Numbers(l.GetPosition(), 3); }, notHeadlight },
      { VectorSpec("focalPoint", 3, AnyNumber),
        [](vtkLight& l, const Value& v) { l.SetFocalPoint(v.Numbers); },
        [](vtkLight& l) { return Numbers(l.GetFocalPoint(), 3); }, notHeadlight },
      { VectorSpec("color", 3, UnitNumber),
        [](vtkLight& l, const Value& v) { l.SetColor(v.Numbers); },
        [](vtkLight& l) { return Numbers(l.GetDiffuseColor(), 3); } },
      { NumberSpec("intensity", NonNegativeNumber),
        [](vtkLight& l, const Value& v) { l.SetIntensity(v.Numbers[0]); },
        [](vtkLight& l) { return Number(l.GetIntensity()); } },
      { BooleanSpec("positional"), [](vtkLight& l, const Value& v) { l.SetPositional(v.Flag); },
        [](vtkLight& l) { return Flag(l.GetPositional() != 0); }, notHeadlight },
      { NumberSpec("coneAngle", ConeNumber),
        [](vtkLight& l, const Value& v) { l.SetConeAngle(v.Numbers[0]); },
        [](vtkLight& l) { return Number(l.GetConeAngle()); }, notHeadlight },
    },
    [](const Values& v, std::string& key, std::string& message)
    {
      // A headlight follows the camera; the others need a direction.
      return v.at("type").Index == VTK_LIGHT_TYPE_HEADLIGHT ||
        !Same3(v.at("position"), v.at("focalPoint")) ||
        Fault(key, message, "focalPoint", "must differ from the light position");
    } };
  return section;
}

//------------------------------------------------------------------------------
const Section<vtkProperty>& MaterialSection()
{
  static const Section<vtkProperty> section = { "a material",
    {
      { VectorSpec("color", 3, UnitNumber),
        [](vtkProperty& p, const Value& v)
        { p.SetColor(v.Numbers[0], v.Numbers[1], v.Numbers[2]); },
        [](vtkProperty& p) { return Numbers(p.GetDiffuseColor(), 3); } },
      { NumberSpec("ambient", UnitNumber),
        [](vtkProperty& p, const Value& v) { p.SetAmbient(v.Numbers[0]); },
        [](vtkProperty& p) { return Number(p.GetAmbient()); } },
      { NumberSpec("diffuse", UnitNumber),
        [](vtkProperty& p, const Value& v) { p.SetDiffuse(v.Numbers[0]); },
        [](vtkProperty& p) { return Number(p.GetDiffuse()); } },
      { NumberSpec("specular", UnitNumber),
        [](vtkProperty& p, const Value& v) { p.SetSpecular(v.Numbers[0]); },
        [](vtkProperty& p) { return Number(p.GetSpecular()); } },
      { NumberSpec("specularPower", PowerNumber),
        [](vtkProperty& p, const Value& v) { p.SetSpecularPower(v.Numbers[0]); },
        [](vtkProperty& p) { return Number(p.GetSpecularPower()); } },
      { NumberSpec("opacity", UnitNumber),
        [](vtkProperty& p, const Value& v) { p.SetOpacity(v.Numbers[0]); },
        [](vtkProperty& p) { return Number(p.GetOpacity()); } },
    } };
  return section;
}

//------------------------------------------------------------------------------
const Section<vtkSDFMapper>& ColoringSection()
{
  static const Section<vtkSDFMapper> section = { "a coloring",
    {
      { ChoiceSpec("mode", "coloring mode", { "solid", "nodes", "steps", "distance" }, 0),
        [](vtkSDFMapper& m, const Value& v) { m.SetColoringMode(v.Index); },
        [](vtkSDFMapper& m) { return Index(m.GetColoringMode()); } },
      // The colour SDF is a node tree: vtkSDFScene reads and writes it.
      { ExternalSpec("colorSDF"), nullptr, nullptr },
      { VectorSpec("scalarRange", 2, AnyNumber),
        [](vtkSDFMapper& m, const Value& v) { m.SetColorRange(v.Numbers[0], v.Numbers[1]); },
        [](vtkSDFMapper& m) { return Numbers(m.GetColorRange(), 2); },
        [](vtkSDFMapper& m) { return m.GetColorRange()[0] < m.GetColorRange()[1]; } },
    },
    [](const Values& v, std::string& key, std::string& message)
    {
      const double* range = v.at("scalarRange").Numbers;
      if (!(range[0] < range[1]))
      {
        std::ostringstream s;
        s << "the minimum must be below the maximum, got [" << range[0] << ", " << range[1] << "]";
        return Fault(key, message, "scalarRange", s.str());
      }
      return v.at("mode").Index != vtkSDFMapper::DISTANCE || v.at("colorSDF").Given ||
        Fault(key, message, "colorSDF", "\"distance\" coloring needs a colorSDF node");
    } };
  return section;
}

//------------------------------------------------------------------------------
const Section<RenderSettings>& RenderSection()
{
  static const Section<RenderSettings> section = { "a render",
    {
      { IntegerVectorSpec("size", 2, 1, "integers [width, height]"),
        [](RenderSettings& r, const Value& v)
        {
          r.Size[0] = static_cast<int>(v.Numbers[0]);
          r.Size[1] = static_cast<int>(v.Numbers[1]);
        },
        [](RenderSettings& r) { return Numbers(r.Size, 2); } },
      { VectorSpec("background", 3, UnitNumber),
        [](RenderSettings& r, const Value& v)
        { std::copy(v.Numbers, v.Numbers + 3, r.Background); },
        [](RenderSettings& r) { return Numbers(r.Background, 3); } },
      { ShadowModeSpec("shadows"),
        [](RenderSettings& r, const Value& v)
        {
          r.Mapper->SetShadows((v.Index & 1) != 0);
          r.ShadowMaps = v.Index >= 2;
        },
        [](RenderSettings& r)
        { return Index((r.Mapper->GetShadows() ? 1 : 0) + (r.ShadowMaps ? 2 : 0)); } },
      { BooleanSpec("ambientOcclusion"),
        [](RenderSettings& r, const Value& v) { r.Mapper->SetAmbientOcclusion(v.Flag); },
        [](RenderSettings& r) { return Flag(r.Mapper->GetAmbientOcclusion()); } },
      { IntegerSpec("maxSteps", 1),
        [](RenderSettings& r, const Value& v)
        { r.Mapper->SetMaximumSteps(static_cast<int>(v.Numbers[0])); },
        [](RenderSettings& r) { return Number(r.Mapper->GetMaximumSteps()); } },
      { BooleanSpec("lightKit"), [](RenderSettings& r, const Value& v) { r.LightKit = v.Flag; },
        [](RenderSettings& r) { return Flag(r.LightKit); } },
      { VectorSpec("bounds", 6, AnyNumber),
        [](RenderSettings& r, const Value& v) { r.Mapper->SetProxyBounds(v.Numbers); },
        [](RenderSettings& r) { return Numbers(r.Mapper->GetProxyBounds(), 6); },
        [](RenderSettings& r)
        { return r.Mapper->GetProxyBounds()[0] <= r.Mapper->GetProxyBounds()[1]; } },
    },
    [](const Values& v, std::string& key, std::string& message)
    {
      const Value& b = v.at("bounds");
      return !b.Given ||
        (b.Numbers[0] < b.Numbers[1] && b.Numbers[2] < b.Numbers[3] &&
          b.Numbers[4] < b.Numbers[5]) ||
        Fault(key, message, "bounds",
          "must be [xmin, xmax, ymin, ymax, zmin, zmax] with each min below its max");
    } };
  return section;
}

//------------------------------------------------------------------------------
const Spec& PropTypeSpec()
{
  static const Spec spec =
    ChoiceSpec("type", "prop type", { "plane", "sphere", "cube", "cylinder", "file" }, 0);
  return spec;
}

const Section<PropParameters>& PropSection(int type)
{
  static const Section<PropParameters> sections[] = {
    { "a plane prop",
      WithLook({ TypeField(), CenterField(), NormalField(), SizeField(2), ResolutionField(1) }) },
    { "a sphere prop",
      WithLook({ TypeField(), CenterField(), RadiusField(), ResolutionField(3) }) },
    { "a cube prop", WithLook({ TypeField(), CenterField(), SizeField(3) }) },
    { "a cylinder prop",
      WithLook({ TypeField(), CenterField(), RadiusField(),
        NumberMember(NumberSpec("height", PositiveNumber), &PropParameters::Height), NormalField(),
        ResolutionField(3) }) },
    { "a file prop",
      WithLook({ TypeField(),
        { FileNameSpec("path"), [](PropParameters& p, const Value& v) { p.Path = v.Text; },
          [](PropParameters& p) { return Text(p.Path); } } }),
      [](const Values& v, std::string& key, std::string& message)
      {
        return v.at("path").Given ||
          Fault(key, message, "path", "missing: a file prop needs a path");
      } },
  };
  return sections[type >= PLANE_PROP && type <= FILE_PROP ? type : SPHERE_PROP];
}
}
