#include "vtkSDFAffine.h"

#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFAffine);

// Packed layout: row0 0-2, row1 3-5, row2 6-8, offset 9-11, then M as a column-major
// mat3 12-20 and its largest singular value 21.
namespace
{
constexpr int MatrixAt = 12;
constexpr int NormAt = 21;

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
  if (!(smallest > 1e-12 * std::max(largest, 1e-30)))
  {
    vtkErrorMacro(<< "affine: the matrix is singular");
  }
  packed.push_back(static_cast<float>(largest));
}

double vtkSDFAffine::GetLipschitz()
{
  this->Update();
  const double child = this->Children.empty() ? 1.0 : this->Children[0]->GetLipschitz();
  return child * this->PackedFloat(NormAt);
}

glm::vec3 vtkSDFAffine::MapPoint(const glm::vec3& p) const
{
  using namespace sdftrace::glsl;
  return sdfAffine(p, sdftrace::ReadMat3(this->Packed, MatrixAt), this->PackedVec3(9));
}

std::string vtkSDFAffine::PointGLSL(vtkSDFGLSLWriter* w, int o)
{
  return "  vec3 q = sdfAffine(p, " + w->UniformMat3(o + MatrixAt) + ", " + w->UniformVec3(o + 9) +
    ");\n";
}

bool vtkSDFAffine::ComputeBounds(double b[6])
{
  this->Update();
  double cb[6];
  if (this->Children.empty() || !this->Children[0]->ComputeBounds(cb))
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
  os << indent << "Lipschitz: " << this->GetLipschitz() << "\n";
}

//------------------------------------------------------------------------------
void vtkSDFAffine::MapPoints(const glm::vec3* __restrict p, glm::vec3* __restrict q, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    q[i] = this->vtkSDFAffine::MapPoint(p[i]);
  }
}
