#include "vtkSDFNodeFactory.h"

#include "vtkObjectFactory.h"
#include "vtkStringArray.h"

#include "vtkSDFAffine.h"
#include "vtkSDFBend.h"
#include "vtkSDFBlend.h"
#include "vtkSDFBlobs.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFGrid.h"
#include "vtkSDFNodeJSONKind.h"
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
template <typename Node>
vtkSDFNode* New()
{
  return Node::New();
}

template <typename Fold, int Operation>
vtkSDFNode* NewFold()
{
  Fold* node = Fold::New();
  node->SetOperation(Operation);
  return node;
}

// A type's constructor and what it reads and writes of its JSON beyond its parameters,
// colour and children (vtkSDFNodeJSONKind.h).
struct Row
{
  std::function<vtkSDFNode*()> Create;
  const sdftrace::NodeJSONKind* Kind;
};

const sdftrace::NodeJSONKind& NoExtras()
{
  static const sdftrace::NodeJSONKind none;
  return none;
}

// Twist and bend bound their Lipschitz constant over their child's box.
const sdftrace::NodeJSONKind& BoundedChild()
{
  static const sdftrace::NodeJSONKind kind{ {}, nullptr, nullptr, true };
  return kind;
}

// Every node type by its JSON type: the operators and transforms here, the primitives
// from the generated table (each asked for its type once).
const std::map<std::string, Row>& Rows()
{
  static std::map<std::string, Row> table;
  static std::once_flag filled;
  std::call_once(filled,
    []
    {
      const sdftrace::NodeJSONKind* none = &NoExtras();
      table = {
        { "affine", { New<vtkSDFAffine>, none } },
        { "bend", { New<vtkSDFBend>, &BoundedChild() } },
        { "blend", { New<vtkSDFBlend>, none } },
        { "blobs", { New<vtkSDFBlobs>, &sdftrace::BlobsJSONKind() } },
        { "difference", { NewFold<vtkSDFBoolean, vtkSDFBoolean::DIFFERENCE>, none } },
        { "intersection", { NewFold<vtkSDFBoolean, vtkSDFBoolean::INTERSECTION>, none } },
        { "nonUniformScale", { New<vtkSDFNonUniformScale>, none } },
        { "onion", { New<vtkSDFOnion>, none } },
        { "rotate", { New<vtkSDFRotate>, none } },
        { "round", { New<vtkSDFRound>, none } },
        { "scale", { New<vtkSDFScale>, none } },
        { "smoothDifference",
          { NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_DIFFERENCE>, none } },
        { "smoothIntersection",
          { NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_INTERSECTION>, none } },
        { "smoothUnion",
          { NewFold<vtkSDFSmoothBoolean, vtkSDFSmoothBoolean::SMOOTH_UNION>, none } },
        { "translate", { New<vtkSDFTranslate>, none } },
        { "twist", { New<vtkSDFTwist>, &BoundedChild() } },
        { "union", { NewFold<vtkSDFBoolean, vtkSDFBoolean::UNION>, none } },
      };
      for (sdftrace::PrimitiveConstructor create : sdftrace::PrimitiveConstructors)
      {
        vtkSDFPrimitive* node = create();
        table[node->GetNodeType()] = { [create]() -> vtkSDFNode* { return create(); }, none };
        node->Delete();
      }
    });
  return table;
}

// Types read from JSON that the factory does not list: a grid's values live in field
// data beside the JSON, so a grid made from its name alone would have none.
const std::map<std::string, Row>& JSONOnlyRows()
{
  static const std::map<std::string, Row> table = {
    { "grid", { New<vtkSDFGrid>, &sdftrace::GridJSONKind() } },
  };
  return table;
}

const Row* FindRow(const std::string& type)
{
  for (const auto* table : { &Rows(), &JSONOnlyRows() })
  {
    auto found = table->find(type);
    if (found != table->end())
    {
      return &found->second;
    }
  }
  return nullptr;
}
}

vtkSDFNode* sdftrace::CreateNodeForJSON(const std::string& type, const NodeJSONKind*& kind)
{
  const Row* row = FindRow(type);
  kind = row ? row->Kind : nullptr;
  return row ? row->Create() : nullptr;
}

const sdftrace::NodeJSONKind& sdftrace::FindNodeJSONKind(const std::string& type)
{
  const Row* row = FindRow(type);
  return row ? *row->Kind : NoExtras();
}

vtkSDFNode* vtkSDFNodeFactory::CreateNode(const char* type)
{
  if (!type)
  {
    return nullptr;
  }
  const auto& table = Rows();
  auto found = table.find(type);
  return found == table.end() ? nullptr : found->second.Create();
}

void vtkSDFNodeFactory::GetNodeTypes(vtkStringArray* names)
{
  names->Reset();
  for (const auto& entry : Rows())
  {
    names->InsertNextValue(entry.first);
  }
}

void vtkSDFNodeFactory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NodeTypes: " << Rows().size() << "\n";
}
