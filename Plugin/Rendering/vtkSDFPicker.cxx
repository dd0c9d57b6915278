#include "vtkSDFPicker.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkAssemblyNode.h"
#include "vtkAssemblyPath.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProp3DCollection.h"
#include "vtkPropCollection.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkSDFFoldNode.h"
#include "vtkSDFMapper.h"
#include "vtkSDFNode.h"
#include "vtkSDFUnaryNode.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
double BoxDiagonal(const double b[6])
{
  const double dx = b[1] - b[0], dy = b[3] - b[2], dz = b[5] - b[4];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The unit normal of sdf at x by central differences (facing against the ray u where
// there is no gradient).
void SurfaceNormal(vtkSDFNode* sdf, const double x[3], double scale, const double u[3], double n[3])
{
  // The step stays above the float rounding of the coordinates (a smaller one would
  // differentiate rounding noise).
  const double h = std::max(
    { 1e-4 * scale, 1e-3 * std::abs(x[0]), 1e-3 * std::abs(x[1]), 1e-3 * std::abs(x[2]), 1e-7 });
  for (int i = 0; i < 3; ++i)
  {
    glm::vec3 xp(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
    glm::vec3 xm = xp;
    xp[i] = static_cast<float>(x[i] + h);
    xm[i] = static_cast<float>(x[i] - h);
    n[i] = static_cast<double>(sdf->Evaluate(xp)) - static_cast<double>(sdf->Evaluate(xm));
  }
  if (!(vtkMath::Normalize(n) > 0.0))
  {
    // No gradient (inside a flat region): face the ray.
    for (int i = 0; i < 3; ++i)
    {
      n[i] = -u[i];
    }
  }
}

/** Clips [s0, s1] of the ray x + s * u to the box; false when nothing is left. */
bool ClipToBox(const double b[6], const double x[3], const double u[3], double& s0, double& s1)
{
  for (int i = 0; i < 3; ++i)
  {
    if (u[i] == 0.0)
    {
      if (x[i] < b[2 * i] || x[i] > b[2 * i + 1])
      {
        return false;
      }
      continue;
    }
    double a = (b[2 * i] - x[i]) / u[i];
    double c = (b[2 * i + 1] - x[i]) / u[i];
    if (a > c)
    {
      std::swap(a, c);
    }
    s0 = std::max(s0, a);
    s1 = std::min(s1, c);
  }
  return s0 <= s1;
}

/**
 * A pass-through node that remembers the point and value of its last evaluation. Probes
 * above every node of a copy of the tree report each child's point in its own frame,
 * which the node classes compute in protected maps (vtkSDFUnaryNode::MapPoint).
 */
class vtkSDFPickProbe : public vtkSDFUnaryNode
{
public:
  static vtkSDFPickProbe* New();
  vtkTypeMacro(vtkSDFPickProbe, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override
  {
    this->Superclass::PrintSelf(os, indent);
    os << indent << "Seen: " << this->Seen << "\n";
  }

  const char* GetNodeType() override { return "pickProbe"; }
  bool ComputeBounds(double b[6]) override
  {
    return this->GetNumberOfChildren() > 0 && this->GetChild(0)->ComputeBounds(b);
  }

  float Evaluate(const glm::vec3& p) const override
  {
    const float d = this->Children[0]->Evaluate(p);
    this->Point = p;
    this->Value = d;
    this->Seen = true;
    return d;
  }
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override
  {
    for (int i = 0; i < n; ++i)
    {
      d[i] = this->Evaluate(p.Get(i));
    }
  }

  // Written by the const Evaluate(): the probe exists to observe evaluation.
  mutable glm::vec3 Point = glm::vec3(0.0f);
  mutable float Value = 0.0f;
  mutable bool Seen = false;

protected:
  vtkSDFPickProbe() = default;
  ~vtkSDFPickProbe() override = default;

private:
  vtkSDFPickProbe(const vtkSDFPickProbe&) = delete;
  void operator=(const vtkSDFPickProbe&) = delete;
};
vtkStandardNewMacro(vtkSDFPickProbe);

/**
 * A probe above a copy of `node`: transforms and folds are copied (class, operation,
 * current parameter values) with probes above their children; leaves, and nodes of
 * other kinds, are shared, not copied, so the user's tree is never modified.
 */
vtkSmartPointer<vtkSDFPickProbe> ProbedCopy(vtkSDFNode* node, std::vector<vtkSDFPickProbe*>& probes)
{
  auto probe = vtkSmartPointer<vtkSDFPickProbe>::New();
  probes.push_back(probe);
  auto* fold = vtkSDFFoldNode::SafeDownCast(node);
  if (node->GetNumberOfChildren() == 0 || !(fold || vtkSDFUnaryNode::SafeDownCast(node)))
  {
    probe->SetInput(node);
    return probe;
  }
  auto copy = vtkSmartPointer<vtkSDFNode>::Take(node->NewInstance());
  if (fold)
  {
    // Before the parameters: the operation decides which ones the node has.
    vtkSDFFoldNode::SafeDownCast(copy)->SetOperation(fold->GetOperation());
  }
  for (int i = 0; i < node->GetNumberOfParameters(); ++i)
  {
    const char* name = node->GetParameterName(i);
    if (node->GetParameterSize(i) == 3)
    {
      double v[3];
      node->GetParameterVector(name, v);
      copy->SetParameter(name, v[0], v[1], v[2]);
    }
    else
    {
      copy->SetParameter(name, node->GetParameter(name));
    }
  }
  for (int i = 0; i < node->GetNumberOfChildren(); ++i)
  {
    copy->AddChild(ProbedCopy(node->GetChild(i), probes));
  }
  probe->SetInput(copy);
  return probe;
}

/** The nodes without children below `node` (for the approximate fallback). */
void CollectLeaves(vtkSDFNode* node, std::vector<vtkSDFNode*>& leaves)
{
  if (node->GetNumberOfChildren() == 0)
  {
    leaves.push_back(node);
    return;
  }
  for (int i = 0; i < node->GetNumberOfChildren(); ++i)
  {
    CollectLeaves(node->GetChild(i), leaves);
  }
}
}

vtkStandardNewMacro(vtkSDFPicker);

//------------------------------------------------------------------------------
vtkSDFPicker::vtkSDFPicker() = default;
vtkSDFPicker::~vtkSDFPicker() = default;

//------------------------------------------------------------------------------
void vtkSDFPicker::ResetPickInfo()
{
  this->Superclass::ResetPickInfo();
  this->SDFNode = nullptr;
  this->LeafNode = nullptr;
  this->LeafPosition[0] = this->LeafPosition[1] = this->LeafPosition[2] = 0.0;
}

//------------------------------------------------------------------------------
double vtkSDFPicker::GetDistance()
{
  return this->Path ? this->GlobalTMin * this->SegmentLength : -1.0;
}

//------------------------------------------------------------------------------
double vtkSDFPicker::IntersectWithLine(const double p1[3], const double p2[3], double tol,
  vtkAssemblyPath* path, vtkProp3D* prop, vtkAbstractMapper3D* mapper)
{
  if (vtkSDFMapper::SafeDownCast(mapper))
  {
    return VTK_DOUBLE_MAX;
  }
  return this->Superclass::IntersectWithLine(p1, p2, tol, path, prop, mapper);
}

//------------------------------------------------------------------------------
int vtkSDFPicker::Pick3DInternal(vtkRenderer* ren, double p1World[4], double p2World[4])
{
  this->SegmentLength = std::sqrt(vtkMath::Distance2BetweenPoints(p1World, p2World));
  if (!ren)
  {
    return this->Superclass::Pick3DInternal(ren, p1World, p2World);
  }
  // Pick3DPoint(p1, p2, ren) passes three-component points: no w to read.
  const double w1[4] = { p1World[0], p1World[1], p1World[2], 1.0 };
  const double w2[4] = { p2World[0], p2World[1], p2World[2], 1.0 };

  vtkPropCollection* props = this->PickFromList ? this->GetPickList() : ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  vtkProp* prop;
  for (props->InitTraversal(pit); (prop = props->GetNextProp(pit));)
  {
    vtkAssemblyPath* path;
    for (prop->InitPathTraversal(); (path = prop->GetNextPath());)
    {
      auto* actor = vtkActor::SafeDownCast(path->GetLastNode()->GetViewProp());
      auto* mapper = actor ? vtkSDFMapper::SafeDownCast(actor->GetMapper()) : nullptr;
      vtkMatrix4x4* matrix = path->GetLastNode()->GetMatrix();
      if (!mapper || !matrix || !actor->GetPickable() || !actor->GetVisibility() ||
        actor->GetProperty()->GetOpacity() <= 0.0)
      {
        continue;
      }
      vtkNew<vtkMatrix4x4> inverse;
      vtkMatrix4x4::Invert(matrix, inverse);
      double m1[4], m2[4];
      inverse->MultiplyPoint(w1, m1);
      inverse->MultiplyPoint(w2, m2);
      for (int i = 0; i < 3; ++i)
      {
        m1[i] /= m1[3];
        m2[i] /= m2[3];
      }
      double x[3], n[3];
      const double t = this->IntersectSDFWithLine(m1, m2, mapper, x, n);
      if (t >= VTK_DOUBLE_MAX)
      {
        continue;
      }
      const double x4[4] = { x[0], x[1], x[2], 1.0 };
      double xw[4];
      matrix->MultiplyPoint(x4, xw);
      for (int i = 0; i < 3; ++i)
      {
        xw[i] /= xw[3];
      }

      // Every prop hit, at its nearest hit, as vtkPicker lists them.
      const int previous = this->Prop3Ds->IsItemPresent(prop) - 1;
      if (previous >= 0)
      {
        double old[3];
        this->PickedPositions->GetPoint(previous, old);
        if (vtkMath::Distance2BetweenPoints(w1, xw) < vtkMath::Distance2BetweenPoints(w1, old))
        {
          this->PickedPositions->SetPoint(previous, xw);
        }
      }
      else
      {
        this->Prop3Ds->AddItem(static_cast<vtkProp3D*>(prop));
        this->PickedPositions->InsertNextPoint(xw);
        this->Actors->AddItem(actor);
      }

      if (t < this->GlobalTMin)
      {
        this->ResetPickInfo();
        this->GlobalTMin = t;
        this->SetPath(path);
        this->Mapper = mapper;
        this->SDFNode = mapper->GetEffectiveSDF();
        // Normals transform by the inverse transpose (the actor may scale non-uniformly).
        double nw[3];
        for (int i = 0; i < 3; ++i)
        {
          this->MapperPosition[i] = x[i];
          this->MapperNormal[i] = n[i];
          this->PickPosition[i] = xw[i];
          nw[i] = inverse->GetElement(0, i) * n[0] + inverse->GetElement(1, i) * n[1] +
            inverse->GetElement(2, i) * n[2];
        }
        vtkMath::Normalize(nw);
        std::copy(nw, nw + 3, this->PickNormal);
      }
    }
  }
  // Before vtkPicker's loop, which fires PickEvent: observers see the leaf. A nearer mesh
  // found there clears it again (ResetPickInfo).
  if (this->SDFNode)
  {
    this->LeafNode = this->FindLeaf(this->SDFNode, this->MapperPosition, this->LeafPosition);
  }
  return this->Superclass::Pick3DInternal(ren, p1World, p2World);
}

//------------------------------------------------------------------------------
double vtkSDFPicker::IntersectSDFWithLine(
  const double p1[3], const double p2[3], vtkSDFMapper* mapper, double x[3], double n[3])
{
  vtkSDFNode* sdf = mapper->GetEffectiveSDF();
  std::string msg;
  if (!sdf || !sdf->Validate(msg))
  {
    // The mapper reports why it draws nothing; nothing is there to pick.
    return VTK_DOUBLE_MAX;
  }
  // GetBounds() settles the mapper's time (its own, or its input's) as drawing does.
  mapper->GetBounds();
  sdf->SetTime(mapper->GetEffectiveTime());
  sdf->Update();
  const double lipschitz = sdf->GetLipschitz();
  double u[3] = { p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2] };
  const double length = vtkMath::Normalize(u);
  if (!(lipschitz > 0.0) || !std::isfinite(lipschitz) || !(length > 0.0))
  {
    return VTK_DOUBLE_MAX;
  }

  // The box the mapper traces in: the SDF's, limited by ProxyBounds; ProxyBounds alone
  // for an unbounded SDF; none (the near-far segment) for an unbounded SDF without it.
  double s0 = 0.0, s1 = length;
  double box[6];
  const double* user = mapper->GetProxyBounds();
  const bool userBox = user[0] <= user[1] && user[2] <= user[3] && user[4] <= user[5];
  bool bounded = sdf->ComputeBounds(box);
  if (bounded && userBox)
  {
    for (int i = 0; i < 3; ++i)
    {
      box[2 * i] = std::max(box[2 * i], user[2 * i]);
      box[2 * i + 1] = std::min(box[2 * i + 1], user[2 * i + 1]);
    }
  }
  else if (!bounded && userBox)
  {
    std::copy(user, user + 6, box);
    bounded = true;
  }
  double scale = length;
  if (bounded)
  {
    if (!(box[0] <= box[1] && box[2] <= box[3] && box[4] <= box[5]))
    {
      return VTK_DOUBLE_MAX;
    }
    const double diagonal = BoxDiagonal(box);
    scale = diagonal > 0.0 ? diagonal : length;
    // The mapper's padding: surfaces touching the bounds are not cut.
    const double pad = 1e-3 * diagonal + 1e-6;
    for (int i = 0; i < 3; ++i)
    {
      box[2 * i] -= pad;
      box[2 * i + 1] += pad;
    }
    if (!ClipToBox(box, p1, u, s0, s1))
    {
      return VTK_DOUBLE_MAX;
    }
  }
  else if (sdf->ComputeFiniteBounds(box) && BoxDiagonal(box) > 0.0)
  {
    scale = BoxDiagonal(box);
  }
  const double eps = this->RelativeTolerance * scale;
  auto eval = [&](double s)
  {
    return static_cast<double>(sdf->Evaluate(glm::vec3(static_cast<float>(p1[0] + s * u[0]),
      static_cast<float>(p1[1] + s * u[1]), static_cast<float>(p1[2] + s * u[2]))));
  };

  // Sphere tracing, the step divided by the Lipschitz constant. Within the tolerance of
  // the surface the step is at least the tolerance, so that it crosses the surface rather
  // than crawl towards it; a hit is a change of sign. A ray that only passes within the
  // tolerance goes on, to what lies behind. A ray that starts inside the solid (the near
  // plane or the box cuts it) hits where it starts, as in the mapper.
  double s = s0;
  double d = eval(s);
  bool hit = d <= 0.0;
  double b = s;
  double fb = d;
  for (int i = 0; i < this->MaximumSteps && !hit; ++i)
  {
    b = s + std::max(d / lipschitz, d < eps ? eps : 0.0);
    if (b > s1)
    {
      return VTK_DOUBLE_MAX;
    }
    fb = eval(b);
    if (fb <= 0.0)
    {
      hit = true;
      break;
    }
    s = b;
    d = fb;
  }
  if (!hit)
  {
    return VTK_DOUBLE_MAX;
  }
  if (s < b)
  {
    // Bisection between the last point outside (s) and the first inside (b), then the
    // secant within the last bracket.
    double a = s, fa = d;
    for (int i = 0; i < 64 && b - a > 1e-3 * eps; ++i)
    {
      const double m = 0.5 * (a + b);
      const double fm = eval(m);
      if (fm > 0.0)
      {
        a = m;
        fa = fm;
      }
      else
      {
        b = m;
        fb = fm;
      }
    }
    s = fa - fb > 0.0 ? a + (b - a) * fa / (fa - fb) : 0.5 * (a + b);
  }
  for (int i = 0; i < 3; ++i)
  {
    x[i] = p1[i] + s * u[i];
  }

  SurfaceNormal(sdf, x, scale, u, n);
  return s / length;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFPicker::FindLeaf(vtkSDFNode* root, const double x[3], double leafX[3])
{
  const glm::vec3 p(static_cast<float>(x[0]), static_cast<float>(x[1]), static_cast<float>(x[2]));
  for (int i = 0; i < 3; ++i)
  {
    leafX[i] = x[i];
  }
  if (root->GetNumberOfChildren() == 0)
  {
    return root;
  }
  std::vector<vtkSDFPickProbe*> probes;
  vtkSmartPointer<vtkSDFPickProbe> top = ProbedCopy(root, probes);
  top->SetTime(root->GetTime());
  top->Update();
  for (vtkSDFPickProbe* probe : probes)
  {
    probe->Seen = false;
  }
  const float value = top->Evaluate(p);
  const float expected = root->Evaluate(p);
  if (std::abs(value - expected) <= 1e-6f * (1.0f + std::abs(expected)))
  {
    // Down the copy: through transforms to their child; at a fold, to the child whose
    // value is closest to the fold's own (the one that decides it there).
    vtkSDFPickProbe* probe = top;
    for (;;)
    {
      vtkSDFNode* node = probe->GetChild(0);
      vtkSDFPickProbe* next = nullptr;
      float best = VTK_FLOAT_MAX;
      for (int i = 0; i < node->GetNumberOfChildren(); ++i)
      {
        auto* child = vtkSDFPickProbe::SafeDownCast(node->GetChild(i));
        if (!child)
        {
          break; // a shared node: its children are not probed
        }
        const float gap = std::abs(std::abs(child->Value) - std::abs(probe->Value));
        if (child->Seen && gap < best)
        {
          best = gap;
          next = child;
        }
      }
      if (!next)
      {
        for (int i = 0; i < 3; ++i)
        {
          leafX[i] = probe->Point[i];
        }
        return node;
      }
      probe = next;
    }
  }

  // The copy does not evaluate like the tree (a node with state beyond its parameters):
  // the leaf whose own value, in the root's frame, is closest to zero.
  vtkWarningMacro(<< "The SDF's " << root->GetNodeType()
                  << " tree could not be copied to follow the hit into its leaves; "
                     "GetLeafNode() is approximate");
  std::vector<vtkSDFNode*> leaves;
  CollectLeaves(root, leaves);
  vtkSDFNode* leaf = leaves.front();
  float best = VTK_FLOAT_MAX;
  for (vtkSDFNode* candidate : leaves)
  {
    const float v = std::abs(candidate->Evaluate(p));
    if (v < best)
    {
      best = v;
      leaf = candidate;
    }
  }
  return leaf;
}

//------------------------------------------------------------------------------
void vtkSDFPicker::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSteps: " << this->MaximumSteps << "\n";
  os << indent << "RelativeTolerance: " << this->RelativeTolerance << "\n";
  os << indent << "SDFNode: " << this->SDFNode << "\n";
  os << indent << "LeafNode: " << this->LeafNode << "\n";
  os << indent << "LeafPosition: (" << this->LeafPosition[0] << ", " << this->LeafPosition[1]
     << ", " << this->LeafPosition[2] << ")\n";
  os << indent << "Distance: " << this->GetDistance() << "\n";
}
