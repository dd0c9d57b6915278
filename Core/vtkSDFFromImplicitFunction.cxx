#include "vtkSDFFromImplicitFunction.h"

#include "vtkAbstractTransform.h"
#include "vtkBox.h"
#include "vtkCylinder.h"
#include "vtkImplicitBoolean.h"
#include "vtkImplicitFunctionCollection.h"
#include "vtkLinearTransform.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkSDFAffine.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFCylinder.h"
#include "vtkSDFPlane.h"
#include "vtkSDFRotate.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTranslate.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"

#include <cmath>

vtkStandardNewMacro(vtkSDFFromImplicitFunction);

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFFromImplicitFunction::Convert(vtkImplicitFunction* f)
{
  this->LastError.clear();
  if (!f)
  {
    this->LastError = "no function";
    return nullptr;
  }
  vtkSDFNode* shape = this->ConvertShape(f);
  if (!shape || !f->GetTransform())
  {
    return shape;
  }
  // VTK evaluates F(T(x)): the transform maps world points into the function's frame,
  // exactly what the affine node's domain map does.
  auto* linear = vtkLinearTransform::SafeDownCast(f->GetTransform());
  if (!linear)
  {
    shape->Delete();
    this->LastError = std::string("non-linear transform ") + f->GetTransform()->GetClassName();
    return nullptr;
  }
  vtkNew<vtkMatrix4x4> m;
  linear->GetMatrix(m);
  vtkSDFAffine* affine = vtkSDFAffine::New();
  affine->SetMatrix(m);
  affine->SetInput(shape);
  shape->Delete();
  return affine;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFFromImplicitFunction::ConvertShape(vtkImplicitFunction* f)
{
  if (auto* s = vtkSphere::SafeDownCast(f))
  {
    vtkSDFSphere* n = vtkSDFSphere::New();
    n->SetCenter(s->GetCenter()[0], s->GetCenter()[1], s->GetCenter()[2]);
    n->SetRadius(s->GetRadius());
    return n;
  }
  if (auto* b = vtkBox::SafeDownCast(f))
  {
    double bounds[6];
    b->GetBounds(bounds);
    vtkSDFBox* n = vtkSDFBox::New();
    n->SetCenter(
      0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
    n->SetSize(
      0.5 * (bounds[1] - bounds[0]), 0.5 * (bounds[3] - bounds[2]), 0.5 * (bounds[5] - bounds[4]));
    return n;
  }
  if (auto* p = vtkPlane::SafeDownCast(f))
  {
    double nrm[3];
    p->GetNormal(nrm);
    const double len = vtkMath::Norm(nrm);
    if (!(len > 0.0))
    {
      this->LastError = "vtkPlane with a zero normal";
      return nullptr;
    }
    // VTK's plane value n.(x - o) is a distance only for a unit normal: normalize.
    vtkSDFPlane* n = vtkSDFPlane::New();
    n->SetNormal(nrm[0] / len, nrm[1] / len, nrm[2] / len);
    n->SetOffset(vtkMath::Dot(nrm, p->GetOrigin()) / len);
    return n;
  }
  if (auto* c = vtkCylinder::SafeDownCast(f))
  {
    // vtkCylinder's value is r_perp^2 - R^2 about an axis through its centre; the node is
    // the exact distance about Y, rotated onto the axis and moved to the centre.
    double axis[3];
    c->GetAxis(axis);
    const double len = vtkMath::Norm(axis);
    if (!(len > 0.0))
    {
      this->LastError = "vtkCylinder with a zero axis";
      return nullptr;
    }
    vtkSDFCylinder* cyl = vtkSDFCylinder::New();
    cyl->SetRadius(c->GetRadius());
    const double y[3] = { 0.0, 1.0, 0.0 };
    double rot[3];
    vtkMath::Cross(y, axis, rot);
    const double s = vtkMath::Norm(rot);
    const double angle = vtkMath::DegreesFromRadians(std::atan2(s, vtkMath::Dot(y, axis)));
    vtkSDFRotate* r = vtkSDFRotate::New();
    if (s > 1e-12)
    {
      r->SetAxis(rot[0], rot[1], rot[2]);
    }
    else
    {
      r->SetAxis(1.0, 0.0, 0.0);
    }
    r->SetParameter("angle", s > 1e-12 ? angle : (axis[1] < 0 ? 180.0 : 0.0));
    r->SetInput(cyl);
    cyl->Delete();
    vtkSDFTranslate* t = vtkSDFTranslate::New();
    t->SetOffset(c->GetCenter()[0], c->GetCenter()[1], c->GetCenter()[2]);
    t->SetInput(r);
    r->Delete();
    return t;
  }
  if (auto* boolean = vtkImplicitBoolean::SafeDownCast(f))
  {
    vtkImplicitFunctionCollection* fs = boolean->GetFunction();
    if (!fs || fs->GetNumberOfItems() == 0)
    {
      this->LastError = "vtkImplicitBoolean without functions";
      return nullptr;
    }
    auto op = vtkSmartPointer<vtkSDFBoolean>::New();
    switch (boolean->GetOperationType())
    {
      case vtkImplicitBoolean::VTK_UNION:
        op->SetOperationToUnion();
        break;
      case vtkImplicitBoolean::VTK_INTERSECTION:
        op->SetOperationToIntersection();
        break;
      case vtkImplicitBoolean::VTK_DIFFERENCE:
        op->SetOperationToDifference();
        break;
      default:
        this->LastError = "vtkImplicitBoolean union of magnitudes has no SDF equivalent";
        return nullptr;
    }
    std::vector<vtkSmartPointer<vtkSDFNode>> children;
    fs->InitTraversal();
    while (vtkImplicitFunction* child = fs->GetNextItem())
    {
      vtkSDFNode* n = this->Convert(child);
      if (!n)
      {
        return nullptr;
      }
      children.emplace_back();
      children.back().TakeReference(n);
    }
    if (boolean->GetOperationType() == vtkImplicitBoolean::VTK_DIFFERENCE && children.size() > 2)
    {
      // VTK subtracts every later function from the first: first minus their union.
      vtkNew<vtkSDFBoolean> rest;
      for (size_t i = 1; i < children.size(); ++i)
      {
        rest->AddChild(children[i]);
      }
      op->AddChild(children[0]);
      op->AddChild(rest);
    }
    else if (boolean->GetOperationType() == vtkImplicitBoolean::VTK_DIFFERENCE &&
      children.size() == 1)
    {
      op->SetOperationToUnion();
      op->AddChild(children[0]);
    }
    else
    {
      for (auto& c : children)
      {
        op->AddChild(c);
      }
    }
    op->Register(nullptr);
    return op;
  }
  this->LastError = std::string(f->GetClassName()) + " has no SDF equivalent";
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkSDFFromImplicitFunction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << this->LastError << "\n";
}
