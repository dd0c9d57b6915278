#include "vtkSDFNodeFactory.h"

#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include "vtkSDFAffine.h"
#include "vtkSDFBend.h"
#include "vtkSDFBlend.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFBox.h"
#include "vtkSDFCappedCylinder.h"
#include "vtkSDFCapsule.h"
#include "vtkSDFCone.h"
#include "vtkSDFCylinder.h"
#include "vtkSDFDifference.h"
#include "vtkSDFEllipsoid.h"
#include "vtkSDFIntersection.h"
#include "vtkSDFNonUniformScale.h"
#include "vtkSDFOnion.h"
#include "vtkSDFPlane.h"
#include "vtkSDFRotate.h"
#include "vtkSDFRound.h"
#include "vtkSDFRoundedBox.h"
#include "vtkSDFScale.h"
#include "vtkSDFSmoothDifference.h"
#include "vtkSDFSmoothIntersection.h"
#include "vtkSDFSmoothUnion.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTorus.h"
#include "vtkSDFTranslate.h"
#include "vtkSDFTwist.h"
#include "vtkSDFUnion.h"

#include <cstring>

vtkStandardNewMacro(vtkSDFNodeFactory);

namespace
{
struct Entry
{
  const char* Type;
  vtkSDFNode* (*Create)();
};

const Entry Entries[] = {
  { "affine", []() -> vtkSDFNode* { return vtkSDFAffine::New(); } },
  { "bend", []() -> vtkSDFNode* { return vtkSDFBend::New(); } },
  { "blend", []() -> vtkSDFNode* { return vtkSDFBlend::New(); } },
  { "blobs", []() -> vtkSDFNode* { return vtkSDFBlobs::New(); } },
  { "box", []() -> vtkSDFNode* { return vtkSDFBox::New(); } },
  { "cappedCylinder", []() -> vtkSDFNode* { return vtkSDFCappedCylinder::New(); } },
  { "capsule", []() -> vtkSDFNode* { return vtkSDFCapsule::New(); } },
  { "cone", []() -> vtkSDFNode* { return vtkSDFCone::New(); } },
  { "cylinder", []() -> vtkSDFNode* { return vtkSDFCylinder::New(); } },
  { "difference", []() -> vtkSDFNode* { return vtkSDFDifference::New(); } },
  { "ellipsoid", []() -> vtkSDFNode* { return vtkSDFEllipsoid::New(); } },
  { "intersection", []() -> vtkSDFNode* { return vtkSDFIntersection::New(); } },
  { "nonUniformScale", []() -> vtkSDFNode* { return vtkSDFNonUniformScale::New(); } },
  { "onion", []() -> vtkSDFNode* { return vtkSDFOnion::New(); } },
  { "plane", []() -> vtkSDFNode* { return vtkSDFPlane::New(); } },
  { "rotate", []() -> vtkSDFNode* { return vtkSDFRotate::New(); } },
  { "round", []() -> vtkSDFNode* { return vtkSDFRound::New(); } },
  { "roundedBox", []() -> vtkSDFNode* { return vtkSDFRoundedBox::New(); } },
  { "scale", []() -> vtkSDFNode* { return vtkSDFScale::New(); } },
  { "smoothDifference", []() -> vtkSDFNode* { return vtkSDFSmoothDifference::New(); } },
  { "smoothIntersection", []() -> vtkSDFNode* { return vtkSDFSmoothIntersection::New(); } },
  { "smoothUnion", []() -> vtkSDFNode* { return vtkSDFSmoothUnion::New(); } },
  { "sphere", []() -> vtkSDFNode* { return vtkSDFSphere::New(); } },
  { "torus", []() -> vtkSDFNode* { return vtkSDFTorus::New(); } },
  { "translate", []() -> vtkSDFNode* { return vtkSDFTranslate::New(); } },
  { "twist", []() -> vtkSDFNode* { return vtkSDFTwist::New(); } },
  { "union", []() -> vtkSDFNode* { return vtkSDFUnion::New(); } },
};
}

vtkSDFNode* vtkSDFNodeFactory::CreateNode(const char* type)
{
  for (const Entry& e : Entries)
  {
    if (type && std::strcmp(type, e.Type) == 0)
    {
      return e.Create();
    }
  }
  return nullptr;
}

void vtkSDFNodeFactory::GetNodeTypes(vtkStringArray* names)
{
  names->Reset();
  for (const Entry& e : Entries)
  {
    names->InsertNextValue(e.Type);
  }
}

void vtkSDFNodeFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NodeTypes: " << sizeof(Entries) / sizeof(Entries[0]) << "\n";
}
