#include "vtkSDFAffine.h"

#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkSDFUnaryDefinition.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFAffine);

// Packed layout: row0 0-2, row1 3-5, row2 6-8, offset 9-11, then M as a column-major
// mat3 12-20, its largest singular value 21 and that value's inverse 22, the region (the
// node's box) min 23-25 and max 26-28.
namespace
{
constexpr int MatrixAt = 12;
constexpr int NormAt = 21;
constexpr int InverseAt = 22;
constexpr int LoAt = 23;
constexpr int HiAt = 26;

glm::mat3 RowsToMat3(const std::vector<float>& v)
{
  glm::mat3 m;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      m[c][r] = v[static_cast<size_t>(3 * r + c)];
    }
  }
  return m;
}
}

vtkSDFAffine::vtkSDFAffine()
{
  this->AddParameter("row0", 1, 0, 0, ANY);
  this->AddParameter("row1", 0, 1, 0, ANY);
  this->AddParameter("row2", 0, 0, 1, ANY);
  this->AddParameter("offset", 0, 0, 0, ANY);
}

void vtkSDFAffine::SetMatrix(vtkMatrix4x4* m)
{
  for (int r = 0; r < 3; ++r)
  {
    const std::string name = "row" + std::to_string(r);
    this->SetParameter(name.c_str(), m->GetElement(r, 0), m->GetElement(r, 1), m->GetElement(r, 2));
  }
  this->SetParameter("offset", m->GetElement(0, 3), m->GetElement(1, 3), m->GetElement(2, 3));
}

void vtkSDFAffine::ComputeDerivedValues(std::vector<float>& packed)
{
  const glm::mat3 m = RowsToMat3(packed);
  sdftrace::PushMat3(packed, m);
  double a[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      a[r][c] = m[c][r];
    }
  }
  double u[3][3], w[3], vt[3][3];
  vtkMath::SingularValueDecomposition3x3(a, u, w, vt);
  const double largest = std::max({ std::abs(w[0]), std::abs(w[1]), std::abs(w[2]) });
  const double smallest = std::min({ std::abs(w[0]), std::abs(w[1]), std::abs(w[2]) });
  const bool singular = !(smallest > 1e-12 * std::max(largest, 1e-30));
  if (singular)
  {
    vtkErrorMacro(<< "affine: the matrix is singular");
  }
  packed.push_back(static_cast<float>(largest));
  packed.push_back(largest > 0.0 ? static_cast<float>(1.0 / largest) : 1.0f);
  // The child's value through M has |M| times its constant; divided by |M| it is a bound
  // again, but outside the box it may fall below the distance to the box (by the ratio
  // of the smallest to the largest singular value): the clamp restores that.
  double cb[6];
  double b[6];
  const bool bounded = !singular && !this->Children.empty() && this->Children[0]->ComputeBounds(cb);
  if (bounded)
  {
    const glm::mat3 inv = glm::inverse(m);
    sdftrace::TransformBox(cb, inv, -(inv * glm::vec3(packed[9], packed[10], packed[11])), b);
  }
  sdftrace::PushRegion(packed, bounded, b);
}

double vtkSDFAffine::GetLocalLipschitz()
{
  this->Update();
  return this->PackedFloat(NormAt);
}

glm::vec3 vtkSDFAffine::MapPoint(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfAffine(p, sdftrace::ReadMat3(this->Packed, MatrixAt), this->PackedVec3(9));
}

float vtkSDFAffine::MapDistance(float d, const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfClampToRegion(
    d * this->PackedFloat(InverseAt), p, this->PackedVec3(LoAt), this->PackedVec3(HiAt), 1.0f);
}

std::string vtkSDFAffine::DistanceGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "sdfClampToRegion(d * " + w->Uniform(o + InverseAt) + ", p, " + w->UniformVec3(o + LoAt) +
    ", " + w->UniformVec3(o + HiAt) + ", 1.0f)";
}

std::string vtkSDFAffine::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = sdfAffine(p, " + w->UniformMat3(o + MatrixAt) + ", " + w->UniformVec3(o + 9) +
    ");\n";
}

bool vtkSDFAffine::ComputeBounds(double b[6])
{
  double cb[6];
  if (!sdftrace::ComputeChildBounds(this, cb))
  {
    return false;
  }
  // The child's box seen from outside: p = M^-1 (q - offset).
  const glm::mat3 inv = glm::inverse(sdftrace::ReadMat3(this->Packed, MatrixAt));
  sdftrace::TransformBox(cb, inv, -(inv * this->PackedVec3(9)), b);
  return true;
}

void vtkSDFAffine::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LocalLipschitz: " << this->GetLocalLipschitz() << "\n";
}

vtkSDFUnaryPointBatchMacro(vtkSDFAffine);

vtkSDFUnaryDistanceBatchMacro(vtkSDFAffine);
