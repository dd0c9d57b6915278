#include "vtkSDFGrid.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeJSONKind.h"
#include "vtkSDFNodeReader.h"
#include "vtkSDFText.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>

vtkStandardNewMacro(vtkSDFGrid);

// Packed layout (no parameters): box min 0..2, box max 3..5, texture-coordinate scale
// 6..8 and offset 9..11 (tc = (q - min) * scale + offset), Lipschitz constant 12.

namespace
{
// What sphere tracing sees outside the box, from the clamped point's value g at distance
// a (see the class comment): a valid bound on either side of the surface.
inline float ExtendOutside(float g, float a)
{
  return a > 0.0f ? (g >= 0.0f ? std::sqrt(a * a + g * g) : g + a) : g;
}

// Largest gradient of the trilinear interpolant of the samples s: in a cell, d/dx is a
// bilinear blend of the four x-edge differences, so |grad| <= |(max x-edge, max y-edge,
// max z-edge)|.
double LargestGradient(const float* s, const int dims[3], const double spacing[3])
{
  const vtkIdType sx = 1;
  const vtkIdType sy = dims[0];
  const vtkIdType sz = static_cast<vtkIdType>(dims[0]) * dims[1];
  const double inv[3] = { 1.0 / spacing[0], 1.0 / spacing[1], 1.0 / spacing[2] };
  vtkSMPThreadLocal<double> localMax(0.0);
  vtkSMPTools::For(0, dims[2] - 1,
    [&](vtkIdType kb, vtkIdType ke)
    {
      double& best = localMax.Local();
      for (vtkIdType k = kb; k < ke; ++k)
      {
        for (vtkIdType j = 0; j < dims[1] - 1; ++j)
        {
          const float* row = s + k * sz + j * sy;
          for (vtkIdType i = 0; i < dims[0] - 1; ++i)
          {
            const float* c = row + i;
            const float v[8] = { c[0], c[sx], c[sy], c[sx + sy], c[sz], c[sx + sz], c[sy + sz],
              c[sx + sy + sz] };
            const double mx = std::max({ std::abs(v[1] - v[0]), std::abs(v[3] - v[2]),
                                std::abs(v[5] - v[4]), std::abs(v[7] - v[6]) }) *
              inv[0];
            const double my = std::max({ std::abs(v[2] - v[0]), std::abs(v[3] - v[1]),
                                std::abs(v[6] - v[4]), std::abs(v[7] - v[5]) }) *
              inv[1];
            const double mz = std::max({ std::abs(v[4] - v[0]), std::abs(v[5] - v[1]),
                                std::abs(v[6] - v[2]), std::abs(v[7] - v[3]) }) *
              inv[2];
            best = std::max(best, mx * mx + my * my + mz * mz);
          }
        }
      }
    });
  double l2 = 0.0;
  for (double v : localMax)
  {
    l2 = std::max(l2, v);
  }
  return std::sqrt(l2);
}

// Whether a sample on the boundary of the grid is negative (the surface is cut open).
bool HasNegativeBoundary(const float* s, const int dims[3])
{
  const vtkIdType sy = dims[0];
  const vtkIdType sz = static_cast<vtkIdType>(dims[0]) * dims[1];
  bool negativeBoundary = false;
  for (vtkIdType k = 0; k < dims[2] && !negativeBoundary; ++k)
  {
    for (vtkIdType j = 0; j < dims[1] && !negativeBoundary; ++j)
    {
      const bool face = k == 0 || k == dims[2] - 1 || j == 0 || j == dims[1] - 1;
      const vtkIdType step = face ? 1 : dims[0] - 1;
      for (vtkIdType i = 0; i < dims[0]; i += step)
      {
        if (s[k * sz + j * sy + i] < 0.0f)
        {
          negativeBoundary = true;
          break;
        }
      }
    }
  }
  return negativeBoundary;
}
}

//------------------------------------------------------------------------------
vtkSDFGrid::vtkSDFGrid()
{
  this->TextureImage = vtkImageData::New();
}

vtkSDFGrid::~vtkSDFGrid()
{
  this->SetImage(nullptr);
  this->TextureImage->Delete();
}

vtkCxxSetObjectMacro(vtkSDFGrid, Image, vtkImageData);

//------------------------------------------------------------------------------
vtkMTimeType vtkSDFGrid::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Image)
  {
    t = std::max(t, this->Image->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
vtkImageData* vtkSDFGrid::GetTextureImage()
{
  this->Update();
  return this->TextureImage;
}

double vtkSDFGrid::GetEffectiveBackground()
{
  this->Update();
  return this->EffectiveBackground;
}

//------------------------------------------------------------------------------
bool vtkSDFGrid::PrepareSamples()
{
  this->Samples = nullptr;
  this->Valid = false;
  this->NegativeBoundary = false;
  this->MeasuredLipschitz = 1.0;
  if (!this->Image)
  {
    vtkErrorMacro(<< "grid: no image set (SetImage)");
    return false;
  }
  vtkImageData* im = this->Image;
  vtkDataArray* values = this->ArrayName.empty()
    ? im->GetPointData()->GetScalars()
    : im->GetPointData()->GetArray(this->ArrayName.c_str());
  int dims[3];
  im->GetDimensions(dims);
  double spacing[3];
  im->GetSpacing(spacing);
  if (!values)
  {
    vtkErrorMacro(<< "grid: the image has no point array '"
                  << (this->ArrayName.empty() ? "(scalars)" : this->ArrayName) << "'");
    return false;
  }
  if (values->GetNumberOfComponents() != 1 ||
    values->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2])
  {
    vtkErrorMacro(<< "grid: the distances must be one value per point");
    return false;
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    vtkErrorMacro(<< "grid: the image needs at least 2 points along each axis, has " << dims[0]
                  << " x " << dims[1] << " x " << dims[2]);
    return false;
  }
  if (!(spacing[0] > 0.0 && spacing[1] > 0.0 && spacing[2] > 0.0))
  {
    vtkErrorMacro(<< "grid: the image spacing must be positive");
    return false;
  }
  if (!im->GetDirectionMatrix()->IsIdentity())
  {
    vtkErrorMacro(<< "grid: oriented images (a direction matrix) are not supported");
    return false;
  }

  // The clamp value: the user's, the level set's background, or no clamping.
  const vtkIdType n = values->GetNumberOfTuples();
  double range[2];
  values->GetRange(range, 0);
  double bg = this->Background;
  if (!(bg > 0.0))
  {
    vtkDataArray* fb = im->GetFieldData()->GetArray("LevelSetBackground");
    bg = (fb && fb->GetNumberOfTuples() > 0) ? fb->GetTuple1(0) : 0.0;
  }
  if (!(bg > 0.0) || !std::isfinite(bg))
  {
    bg = std::max({ std::abs(range[0]), std::abs(range[1]), 1e-30 });
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]))
  {
    vtkErrorMacro(<< "grid: the distances are not all finite");
    return false;
  }
  this->EffectiveBackground = bg;

  // The texture is the input array itself when it already is what the GPU samples;
  // otherwise a clamped float copy.
  this->TextureImage->Initialize();
  this->TextureImage->SetDimensions(dims);
  this->TextureImage->SetOrigin(im->GetOrigin());
  this->TextureImage->SetSpacing(spacing);
  const float fbg = static_cast<float>(bg);
  if (values->GetDataType() == VTK_FLOAT && range[0] >= -fbg && range[1] <= fbg)
  {
    this->TextureImage->GetPointData()->SetScalars(values);
  }
  else
  {
    vtkNew<vtkFloatArray> copy;
    copy->SetName("Distance");
    copy->SetNumberOfTuples(n);
    float* out = copy->GetPointer(0);
    vtkSMPTools::For(0, n,
      [&](vtkIdType b, vtkIdType e)
      {
        for (vtkIdType i = b; i < e; ++i)
        {
          out[i] = std::min(std::max(static_cast<float>(values->GetComponent(i, 0)), -fbg), fbg);
        }
      });
    this->TextureImage->GetPointData()->SetScalars(copy);
  }
  this->Samples = static_cast<float*>(this->TextureImage->GetScalarPointer());

  const double* origin = im->GetOrigin();
  for (int i = 0; i < 3; ++i)
  {
    this->Dimensions[i] = dims[i];
    this->Lo[i] = static_cast<float>(origin[i]);
    this->Hi[i] = static_cast<float>(origin[i] + (dims[i] - 1) * spacing[i]);
    this->InvSpacing[i] = static_cast<float>(1.0 / spacing[i]);
  }

  // At least 1: outside the box the value grows like the distance to it.
  double lipschitz = std::max(1.0, LargestGradient(this->Samples, dims, spacing));
  // g + a outside a negative boundary adds a unit gradient orthogonal to g's.
  const bool negativeBoundary = HasNegativeBoundary(this->Samples, dims);
  if (negativeBoundary)
  {
    lipschitz = std::sqrt(lipschitz * lipschitz + 1.0);
  }
  this->MeasuredLipschitz = lipschitz;
  this->NegativeBoundary = negativeBoundary;
  this->Valid = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFGrid::ComputeDerivedValues(std::vector<float>& packed)
{
  if (!this->PrepareSamples())
  {
    // An empty box: nothing to trace; Evaluate() answers "far away".
    packed.insert(packed.end(), 13, 0.0f);
    packed[12] = 1.0f;
    return;
  }
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(this->Lo[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(this->Hi[i]);
  }
  // Texel centres sit at (i + 0.5) / n: point i of the image.
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(this->InvSpacing[i] / static_cast<float>(this->Dimensions[i]));
  }
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(0.5f / static_cast<float>(this->Dimensions[i]));
  }
  packed.push_back(static_cast<float>(this->MeasuredLipschitz));
}

//------------------------------------------------------------------------------
double vtkSDFGrid::GetLipschitz()
{
  this->Update();
  return this->PackedFloat(12);
}

bool vtkSDFGrid::ComputeBounds(double b[6])
{
  this->Update();
  if (!this->Valid)
  {
    return false;
  }
  // Outside a negative boundary the value g + a falls below the distance a to the image
  // box by at most the background.
  const double pad = this->NegativeBoundary ? this->EffectiveBackground : 0.0;
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] = this->Lo[i] - pad;
    b[2 * i + 1] = this->Hi[i] + pad;
  }
  return true;
}

//------------------------------------------------------------------------------
float vtkSDFGrid::Evaluate(const glm::vec3& p) const
{
  if (!this->Valid || !this->Samples)
  {
    return 1e30f;
  }
  float u[3];
  int i0[3];
  float a2 = 0.0f;
  for (int c = 0; c < 3; ++c)
  {
    const float q = std::min(std::max(p[c], this->Lo[c]), this->Hi[c]);
    a2 += (p[c] - q) * (p[c] - q);
    const float x = (q - this->Lo[c]) * this->InvSpacing[c];
    i0[c] = std::min(std::max(static_cast<int>(std::floor(x)), 0), this->Dimensions[c] - 2);
    u[c] = std::min(std::max(x - static_cast<float>(i0[c]), 0.0f), 1.0f);
  }
  const vtkIdType sy = this->Dimensions[0];
  const vtkIdType sz = sy * this->Dimensions[1];
  const float* c = this->Samples + i0[2] * sz + i0[1] * sy + i0[0];
  auto lerp = [](float a, float b, float t) { return a + t * (b - a); };
  const float x00 = lerp(c[0], c[1], u[0]);
  const float x10 = lerp(c[sy], c[sy + 1], u[0]);
  const float x01 = lerp(c[sz], c[sz + 1], u[0]);
  const float x11 = lerp(c[sz + sy], c[sz + sy + 1], u[0]);
  const float g = lerp(lerp(x00, x10, u[1]), lerp(x01, x11, u[1]), u[2]);
  return ExtendOutside(g, std::sqrt(a2));
}

//------------------------------------------------------------------------------
void vtkSDFGrid::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  const int unit = w->AddTexture(this->TextureImage);
  const std::string lo = w->UniformVec3(o);
  // Explicit LOD 0: the texture has no mipmaps and implicit derivatives are undefined
  // inside the tracing loop.
  floatBody = "  vec3 q = clamp(p, " + lo + ", " + w->UniformVec3(o + 3) +
    ");\n"
    "  float g = textureLod(" +
    vtkSDFGLSLWriter::GetTextureName(unit) + ", (q - " + lo + ") * " + w->UniformVec3(o + 6) +
    " + " + w->UniformVec3(o + 9) +
    ", 0.0f).r;\n"
    "  float a = length(p - q);\n"
    "  return a > 0.0f ? (g >= 0.0f ? sqrt(a * a + g * g) : g + a) : g;\n";
}

//------------------------------------------------------------------------------
void vtkSDFGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Image: " << this->Image << "\n";
  os << indent << "ArrayName: " << (this->ArrayName.empty() ? "(scalars)" : this->ArrayName)
     << "\n";
  os << indent << "FieldName: " << (this->FieldName.empty() ? "(none)" : this->FieldName) << "\n";
  os << indent << "Background: " << this->Background << " (effective " << this->EffectiveBackground
     << ")\n";
  os << indent << "MeasuredLipschitz: " << this->MeasuredLipschitz << "\n";
}

//------------------------------------------------------------------------------
bool vtkSDFGrid::WriteFieldArrays(vtkFieldData* fd)
{
  if (!fd || this->FieldName.empty())
  {
    vtkErrorMacro(<< "grid: WriteFieldArrays needs field data and a FieldName");
    return false;
  }
  this->Update();
  vtkDataArray* values = this->Valid ? this->TextureImage->GetPointData()->GetScalars() : nullptr;
  if (!values)
  {
    vtkErrorMacro(<< "grid: no valid image to write as field arrays");
    return false;
  }
  // A copy, so that the field data does not change when the node's image does.
  vtkNew<vtkFloatArray> v;
  v->DeepCopy(values);
  v->SetName(this->FieldName.c_str());
  vtkNew<vtkDoubleArray> g;
  g->SetName((this->FieldName + GetGeometrySuffix()).c_str());
  const double* origin = this->TextureImage->GetOrigin();
  const double* spacing = this->TextureImage->GetSpacing();
  for (int i = 0; i < 3; ++i)
  {
    g->InsertNextValue(this->Dimensions[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    g->InsertNextValue(origin[i]);
  }
  for (int i = 0; i < 3; ++i)
  {
    g->InsertNextValue(spacing[i]);
  }
  g->InsertNextValue(this->EffectiveBackground);
  fd->AddArray(v);
  fd->AddArray(g);
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFGrid::ReadFieldArrays(vtkFieldData* fd, std::string& error)
{
  const std::string name = this->FieldName;
  const std::string geometryName = name + GetGeometrySuffix();
  vtkDataArray* values = fd ? fd->GetArray(name.c_str()) : nullptr;
  vtkDataArray* g = fd ? fd->GetArray(geometryName.c_str()) : nullptr;
  // Messages quote a long name as its excerpt.
  const std::string quoted = "grid field '" + sdftrace::Excerpt(name) + "': ";
  const std::string quotedGeometry = sdftrace::Excerpt(geometryName);
  if (name.empty() || !values || !g)
  {
    error = quoted + "the data carries no arrays '" + sdftrace::Excerpt(name) + "' and '" +
      quotedGeometry + "'";
    return false;
  }
  if (g->GetNumberOfComponents() != 1 || g->GetNumberOfTuples() != 10)
  {
    error = quoted + "'" + quotedGeometry +
      "' must hold 10 values (dimensions, origin, spacing, background)";
    return false;
  }
  int dims[3];
  double origin[3], spacing[3];
  for (int i = 0; i < 3; ++i)
  {
    const double d = g->GetTuple1(i);
    if (!(d >= 2.0 && d <= VTK_INT_MAX) || d != std::floor(d))
    {
      error = quoted + "the dimensions must be integers of at least 2";
      return false;
    }
    dims[i] = static_cast<int>(d);
    origin[i] = g->GetTuple1(3 + i);
    spacing[i] = g->GetTuple1(6 + i);
  }
  const double n = static_cast<double>(dims[0]) * dims[1] * dims[2];
  if (values->GetNumberOfComponents() != 1 || static_cast<double>(values->GetNumberOfTuples()) != n)
  {
    error =
      quoted + "expected " + std::to_string(static_cast<long long>(n)) + " single-component values";
    return false;
  }
  vtkNew<vtkImageData> image;
  image->SetDimensions(dims);
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  image->GetPointData()->SetScalars(values);
  this->SetImage(image);
  this->SetArrayName(nullptr);
  this->SetBackground(std::max(0.0, g->GetTuple1(9)));
  return true;
}

//------------------------------------------------------------------------------
// JSON: `{"type": "grid", "field": "SDFGrid0"}`; the values are the field arrays named so.
namespace
{
using sdftrace::NodeJSONKind;
using sdftrace::json::Json;

// A grid has no parameters, colour or children in JSON: every other key is unknown.
NodeJSONKind::KeyResult ReadGridKey(sdftrace::NodeReader& reader, vtkSDFNode*,
  const std::string& key, const Json&, const std::string& path)
{
  if (key == "field")
  {
    return NodeJSONKind::READ; // checked by ReadGridField, once every key is known
  }
  reader.Fail(path, "unknown parameter '" + sdftrace::Excerpt(key) + "' for grid");
  return NodeJSONKind::FAILED;
}

bool ReadGridField(
  sdftrace::NodeReader& reader, vtkSDFNode* node, const Json& object, const std::string& path)
{
  auto field = object.find("field");
  if (field == object.end() || !field->is_string() || field->get<std::string>().empty())
  {
    return reader.Fail(
      sdftrace::json::Member(path, "field"), "grid needs a \"field\" string naming its arrays");
  }
  if (!reader.GetArrays())
  {
    return reader.Fail(
      path, "a grid node can only be read with the field data that holds its values");
  }
  auto* grid = static_cast<vtkSDFGrid*>(node);
  grid->SetFieldName(field->get<std::string>().c_str());
  std::string error;
  return grid->ReadFieldArrays(reader.GetArrays(), error) ||
    reader.Fail(sdftrace::json::Member(path, "field"), error);
}

void WriteGridField(vtkSDFNode* node, Json& object)
{
  auto* grid = static_cast<vtkSDFGrid*>(node);
  if (grid->GetFieldName() && *grid->GetFieldName())
  {
    object["field"] = grid->GetFieldName();
  }
}
}

const sdftrace::NodeJSONKind& sdftrace::GridJSONKind()
{
  static const NodeJSONKind kind{ { "field" }, &ReadGridKey, &ReadGridField, false, nullptr,
    &WriteGridField };
  return kind;
}
