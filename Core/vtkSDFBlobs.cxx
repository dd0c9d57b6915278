#include "vtkSDFBlobs.h"

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFLanes.h"
#include "vtkSDFNodeJSONKind.h"
#include "vtkSDFNodeReader.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFNodeWriter.h"
#include "vtkSDFShared.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

vtkStandardNewMacro(vtkSDFBlobs);

// Packed layout: threshold 0, centres 1 .. 3n, then region min (3), region max (3),
// Lipschitz constant (1) and its inverse (1).

vtkSDFBlobs::vtkSDFBlobs()
{
  this->AddParameter("threshold", -1.0, NEGATIVE);
}

int vtkSDFBlobs::AddCenter(double x, double y, double z)
{
  const std::string name = "center" + std::to_string(this->NumberOfCenters);
  this->AddParameter(name.c_str(), x, y, z, ANY);
  this->Modified();
  return this->NumberOfCenters++;
}

int vtkSDFBlobs::GetNumberOfCenters()
{
  return this->NumberOfCenters;
}

void vtkSDFBlobs::SetCenter(int i, double x, double y, double z)
{
  const std::string name = "center" + std::to_string(i);
  this->SetParameter(name.c_str(), x, y, z);
}

void vtkSDFBlobs::GetCenter(int i, double c[3])
{
  const std::string name = "center" + std::to_string(i);
  for (int k = 0; k < 3; ++k)
  {
    c[k] = this->GetParameter(name.c_str(), k);
  }
}

void vtkSDFBlobs::ComputeDerivedValues(std::vector<float>& packed)
{
  const int n = this->NumberOfCenters;
  float t = packed[0];
  if (!(t < 0.0f))
  {
    vtkErrorMacro(<< "blobs.threshold must be negative (got " << t << "): no surface");
    t = -1e-6f;
  }
  if (n == 0)
  {
    vtkErrorMacro(<< "blobs needs at least one centre");
  }
  // Every point farther than sqrt(n |T|) from all centres is outside.
  const float reach = std::sqrt(std::max(n, 1) * -t);
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(-std::numeric_limits<float>::max());
  for (int i = 0; i < std::max(n, 1); ++i)
  {
    glm::vec3 c =
      n ? glm::vec3(packed[1 + 3 * i], packed[2 + 3 * i], packed[3 + 3 * i]) : glm::vec3(0.0f);
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  // A margin beyond the reach: the clamp below must stay clear of the surface, which for
  // one centre touches the sphere of radius reach, or it would flatten it there.
  const float pad = reach * 1.1f + 1e-5f;
  lo -= glm::vec3(pad);
  hi += glm::vec3(pad);
  double region[6];
  sdftrace::SetBox(region, lo, hi);
  // |grad g| <= 2 r_min and r_min <= |p - s_i| for each i; a convex distance is largest
  // at the region's corners.
  float bestReach = std::numeric_limits<float>::max();
  for (int i = 0; i < n; ++i)
  {
    glm::vec3 c(packed[1 + 3 * i], packed[2 + 3 * i], packed[3 + 3 * i]);
    float far = 0.0f;
    for (int k = 0; k < 8; ++k)
    {
      far = std::max(far, glm::length(sdftrace::BoxCorner(region, k) - c));
    }
    bestReach = std::min(bestReach, far);
  }
  if (n == 0)
  {
    bestReach = 1.0f;
  }
  // At least 1 (any larger constant is valid too), so that the value never magnifies F.
  const float lipschitz = std::max(2.0f * bestReach, 1.0f);
  packed.insert(packed.end(), { lo.x, lo.y, lo.z, hi.x, hi.y, hi.z, lipschitz, 1.0f / lipschitz });
}

double vtkSDFBlobs::GetLocalLipschitz()
{
  this->Update();
  return this->PackedFloat(1 + 3 * this->NumberOfCenters + 6);
}

float vtkSDFBlobs::Evaluate(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  const int n = this->NumberOfCenters;
  const int r = 1 + 3 * n;
  const vec3 lo = this->PackedVec3(r);
  const vec3 hi = this->PackedVec3(r + 3);
  const vec3 pc = clamp(p, lo, hi);
  float s = 0.0f;
  for (int i = 0; i < n; ++i)
  {
    s += sdfBlobTerm(pc, this->PackedVec3(1 + 3 * i));
  }
  const float d = 1.0f / std::max(s, 1e-30f) + this->PackedFloat(0);
  return sdfClampToRegion(d * this->PackedFloat(r + 7), p, lo, hi, 1.0f);
}

void vtkSDFBlobs::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  const int n = this->NumberOfCenters;
  const int r = o + 1 + 3 * n;
  const std::string lo = w->UniformVec3(r);
  const std::string hi = w->UniformVec3(r + 3);
  const std::string first = std::to_string(o + 1);
  floatBody = "  vec3 pc = clamp(p, " + lo + ", " + hi +
    ");\n"
    "  float s = 0.0f;\n"
    "  for (int i = 0; i < " +
    std::to_string(n) +
    "; ++i)\n"
    "  {\n"
    "    int k = " +
    first +
    " + 3 * i;\n"
    "    s += sdfBlobTerm(pc, vec3(sdfP[k], sdfP[k + 1], sdfP[k + 2]));\n"
    "  }\n"
    "  float d = 1.0f / max(s, 1e-30f) + " +
    w->Uniform(o) + ";\n  return sdfClampToRegion(d * " + w->Uniform(r + 7) + ", p, " + lo + ", " +
    hi + ", 1.0f);\n";
}

bool vtkSDFBlobs::ComputeBounds(double b[6])
{
  this->Update();
  const int r = 1 + 3 * this->NumberOfCenters;
  sdftrace::SetBox(b, this->PackedVec3(r), this->PackedVec3(r + 3));
  return this->NumberOfCenters > 0;
}

void vtkSDFBlobs::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfCenters: " << this->NumberOfCenters << "\n";
}

//------------------------------------------------------------------------------
void vtkSDFBlobs::EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const
{
  // Evaluate() with the loops exchanged: each centre's term is added to every lane, in
  // the same order as there, so each lane's sum has the same bits.
  using namespace sdftrace::glsl;
  const int count = this->NumberOfCenters;
  const int r = 1 + 3 * count;
  const vec3 lo = this->PackedVec3(r);
  const vec3 hi = this->PackedVec3(r + 3);
  const float offset = this->PackedFloat(0);
  const float inverse = this->PackedFloat(r + 7);
  alignas(32) float s[MaximumBatchSize];
  vtkSDFPointBatch pc;
  sdftrace::ForLanes(
    [&]()
    {
      for (int i = 0; i < n; ++i)
      {
        pc.Set(i, clamp(p.Get(i), lo, hi));
        s[i] = 0.0f;
      }
      for (int c = 0; c < count; ++c)
      {
        const vec3 centre = this->PackedVec3(1 + 3 * c);
        for (int i = 0; i < n; ++i)
        {
          s[i] += sdfBlobTerm(pc.Get(i), centre);
        }
      }
      float* __restrict out = d;
      for (int i = 0; i < n; ++i)
      {
        const float v = 1.0f / std::max(s[i], 1e-30f) + offset;
        out[i] = sdfClampToRegion(v * inverse, p.Get(i), lo, hi, 1.0f);
      }
    });
}

//------------------------------------------------------------------------------
// JSON: the centres are parameters center0, center1, ...; in JSON they form "centers".
namespace
{
using sdftrace::NodeJSONKind;
using sdftrace::json::Json;

bool IsCenterName(const char* name)
{
  const std::string s = name;
  return s.size() > 6 && s.compare(0, 6, "center") == 0 &&
    std::all_of(s.begin() + 6, s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

NodeJSONKind::KeyResult ReadCenters(sdftrace::NodeReader& reader, vtkSDFNode* node,
  const std::string& key, const Json& j, const std::string& path)
{
  if (key != "centers")
  {
    return NodeJSONKind::DECLINED;
  }
  if (!j.is_array())
  {
    reader.Fail(path, "expected an array of centres [x, y, z], got " + sdftrace::json::TypeName(j));
    return NodeJSONKind::FAILED;
  }
  if (j.empty())
  {
    reader.Fail(path, "blobs needs at least one centre");
    return NodeJSONKind::FAILED;
  }
  auto* blobs = static_cast<vtkSDFBlobs*>(node);
  for (size_t i = 0; i < j.size(); ++i)
  {
    const int index = blobs->AddCenter(0.0, 0.0, 0.0);
    if (!reader.ReadParameter(
          blobs, "center" + std::to_string(index), j[i], sdftrace::json::Item(path, i)))
    {
      return NodeJSONKind::FAILED;
    }
  }
  return NodeJSONKind::READ;
}

bool RequireCenters(
  sdftrace::NodeReader& reader, vtkSDFNode* node, const Json&, const std::string& path)
{
  return static_cast<vtkSDFBlobs*>(node)->GetNumberOfCenters() > 0 ||
    reader.Fail(sdftrace::json::Member(path, "centers"), "blobs needs at least one centre");
}

void WriteCenters(vtkSDFNode* node, Json& object)
{
  auto* blobs = static_cast<vtkSDFBlobs*>(node);
  Json centers = Json::array();
  for (int i = 0; i < blobs->GetNumberOfCenters(); ++i)
  {
    centers.push_back(sdftrace::ParameterJson(node, ("center" + std::to_string(i)).c_str(), 3));
  }
  object["centers"] = centers;
}
}

const sdftrace::NodeJSONKind& sdftrace::BlobsJSONKind()
{
  static const NodeJSONKind kind{ { "centers" }, &ReadCenters, &RequireCenters, false,
    &IsCenterName, &WriteCenters };
  return kind;
}
