// vtkSDFNode: evaluation (scalar, gradient, colour, batches), bounds and the Lipschitz
// constant. The tree's structure, parameters and packing are in vtkSDFNode.cxx, its GLSL in
// vtkSDFNodeGLSL.cxx.
#include "vtkSDFNode.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
double vtkSDFNode::GetLipschitz()
{
  // Children are 1-Lipschitz but for grids (their data), and every operator's gradient
  // is a convex combination of (or equal to) its children's.
  double l = 1.0;
  for (vtkSDFNode* c : this->Children)
  {
    l = std::max(l, c->GetLipschitz());
  }
  return l;
}

//------------------------------------------------------------------------------
double vtkSDFNode::EvaluateFunction(double x[3])
{
  this->Update();
  return this->Evaluate(glm::vec3(x[0], x[1], x[2]));
}

//------------------------------------------------------------------------------
void vtkSDFNode::EvaluateGradient(double x[3], double g[3])
{
  this->Update();
  // Central differences with a step relative to the node's size. The
  // evaluation is in float, whose rounding is relative to |x| and |f|: the step is at
  // least 1e-4 |x| (finer steps only difference rounding noise, ~ulp(x) / h) and grows
  // with |f| far from the surface, where no surface lies within |f| / L anyway. The
  // quotient uses the float points actually evaluated, not the nominal 2h.
  double b[6];
  double scale = 1.0;
  if (this->ComputeBounds(b))
  {
    scale = std::max({ b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-6 });
  }
  const glm::vec3 p(x[0], x[1], x[2]);
  const double reach = std::max(scale, std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]));
  const double h = std::max(1e-4 * reach, 1e-3 * std::abs(static_cast<double>(this->Evaluate(p))));
  for (int i = 0; i < 3; ++i)
  {
    glm::vec3 a = p;
    glm::vec3 c = p;
    a[i] = static_cast<float>(x[i] + h);
    c[i] = static_cast<float>(x[i] - h);
    const double step = static_cast<double>(a[i]) - static_cast<double>(c[i]);
    g[i] = step > 0.0
      ? (static_cast<double>(this->Evaluate(a)) - static_cast<double>(this->Evaluate(c))) / step
      : 0.0;
  }
}

//------------------------------------------------------------------------------
namespace
{
thread_local int FiniteBoundsDepth = 0;
}

bool vtkSDFNode::IsComputingFiniteBounds()
{
  return FiniteBoundsDepth > 0;
}

bool vtkSDFNode::ComputeFiniteBounds(double bounds[6])
{
  // Pack first: derived values (a twist's region) must see the true bounds, not these.
  this->Update();
  ++FiniteBoundsDepth;
  const bool bounded = this->ComputeBounds(bounds);
  --FiniteBoundsDepth;
  return bounded;
}

//------------------------------------------------------------------------------
glm::vec4 vtkSDFNode::EvaluateColor(const glm::vec3& p) const
{
  if (this->HasColor || this->Children.empty())
  {
    glm::vec3 c = this->GetColorVector();
    return glm::vec4(this->Evaluate(p), c.x, c.y, c.z);
  }
  return this->EvaluateChildrenColor(p);
}

glm::vec4 vtkSDFNode::EvaluateChildrenColor(const glm::vec3& p) const
{
  glm::vec3 c = this->GetColorVector();
  return glm::vec4(this->Evaluate(p), c.x, c.y, c.z);
}

//------------------------------------------------------------------------------
void vtkSDFNode::EvaluateLanes(const vtkSDFPointBatch& p, float* __restrict d, int n) const
{
  for (int i = 0; i < n; ++i)
  {
    d[i] = this->Evaluate(p.Get(i));
  }
}

//------------------------------------------------------------------------------
void vtkSDFNode::EvaluateBatch(const glm::vec3* p, float* d, int n) const
{
  vtkSDFPointBatch batch;
  batch.Load(p, n);
  this->EvaluateLanes(batch, d, n);
}

//------------------------------------------------------------------------------
void vtkSDFNode::EvaluateMany(const glm::vec3* p, float* d, size_t n) const
{
  vtkSDFPointBatch batch;
  for (size_t i = 0; i < n; i += MaximumBatchSize)
  {
    const int m = static_cast<int>(std::min<size_t>(MaximumBatchSize, n - i));
    batch.Load(p + i, m);
    this->EvaluateLanes(batch, d + i, m);
  }
}
