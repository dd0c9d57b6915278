#include "vtkSDFNodeFactory.h"

#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include "vtkSDFAffine.h"
#include "vtkSDFBend.h"
#include "vtkSDFBlend.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFNonUniformScale.h"
#include "vtkSDFOnion.h"
#include "vtkSDFPrimitive.h"
#include "vtkSDFPrimitiveTable.h"
#include "vtkSDFRotate.h"
#include "vtkSDFRound.h"
#include "vtkSDFScale.h"
#include "vtkSDFSmoothBoolean.h"
#include "vtkSDFTranslate.h"
#include "vtkSDFTwist.h"

#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>

vtkStandardNewMacro(vtkSDFNodeFactory);

namespace
{
template <typename Fold, int Operation>
vtkSDFNode* NewFold()
{
  Fold* node = Fold::New();
  node->SetOperation(Operation);
  return node;
}

using Constructor = std::function<vtkSDFNode*()>;

// Every node type by its JSON type: the operators and transforms here, the primitives
// from the generated table (each asked for its type once).
const std::map<std::string, Constructor>& Constructors()
{
  static std::map<std::string, Constructor> table;
  static std::once_flag filled;
  std::call_once(filled,
    []
    {
      table = {
        { "affine", []() -> vtkSDFNode* { return vtkSDFAffine::New(); } },
        { "bend", []() -> vtkSDFNode* { return vtkSDFBend::New(); } },
        { "blend", []() -> vtkSDFNode* { return vtkSDFBlend::New(); } },
        { "blobs", []() -> vtkSDFNode* { return vtkSDFBlobs::New(); } },
        { "difference", NewFold<vtkSDFBoolean, vtkSDFBoolean::DIFFERENCE> },
        { "intersection", NewFold<vtkSDFBoolean, vtkSDFBoolean::INTERSECTION> },
        { "nonUniformScale", []() -> vtkSDFNode* { return vtkSDFNonUniformScale::New(); } },
        { "onion", []() -> vtkSDFNode* { return vtkSDFOnion::New(); } },
        { "rotate", []() -> vtkSDFNode* { return vtkSDFRotate::New(); } },
        { "round", []() -> vtkSDFNode* { return vtkSDFRound::New(); } },
        { "scale", []() -> vtkSDFNode* { return vtkSDFScale::New(); } },
        { "smoothDifference",
          NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE> },
        { "smoothIntersection",
          NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_INTERSECTION> },
        { "smoothUnion", NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_UNION> },
        { "translate", []() -> vtkSDFNode* { return vtkSDFTranslate::New(); } },
        { "twist", []() -> vtkSDFNode* { return vtkSDFTwist::New(); } },
        { "union", NewFold<vtkSDFBoolean, vtkSDFBoolean::UNION> },
      };
      for (sdftrace::PrimitiveConstructor create : sdftrace::PrimitiveConstructors)
      {
        vtkSDFPrimitive* node = create();
        table[node->GetNodeType()] = [create]() -> vtkSDFNode* { return create(); };
        node->Delete();
      }
    });
  return table;
}
}

vtkSDFNode* vtkSDFNodeFactory::CreateNode(const char* type)
{
  if (!type)
  {
    return nullptr;
  }
  const auto& table = Constructors();
  auto found = table.find(type);
  return found == table.end() ? nullptr : found->second();
}

void vtkSDFNodeFactory::GetNodeTypes(vtkStringArray* names)
{
  names->Reset();
  for (const auto& entry : Constructors())
  {
    names->InsertNextValue(entry.first);
  }
}

void vtkSDFNodeFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NodeTypes: " << Constructors().size() << "\n";
}
