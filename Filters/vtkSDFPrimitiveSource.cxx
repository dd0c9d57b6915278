#include "vtkSDFPrimitiveSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <iterator>
#include <vector>

vtkStandardNewMacro(vtkSDFPrimitiveSource);

//------------------------------------------------------------------------------
vtkSDFPrimitiveSource::vtkSDFPrimitiveSource()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFPrimitiveSource::CreateNode(std::string& error)
{
  vtkSmartPointer<vtkSDFNode> node =
    vtk::TakeSmartPointer(vtkSDFNodeFactory::CreateNode(this->NodeType.c_str()));
  if (!node || node->GetMaximumNumberOfChildren() != 0 || node->GetNumberOfParameters() == 0)
  {
    error = "\"" + this->NodeType + "\" is not an SDF primitive type";
    return nullptr;
  }
  // The node reports a rejected value itself; collect it here instead so that the
  // error is this source's, once.
  vtkNew<vtkCallbackCommand> quiet;
  node->AddObserver(vtkCommand::ErrorEvent, quiet);

  struct Value
  {
    const char* Name;
    const double* V;
    int Size;
  };
  const Value values[] = { { "center", this->Center, 3 }, { "radius", &this->Radius, 1 },
    { "size", this->Size, 3 }, { "majorRadius", &this->MajorRadius, 1 },
    { "minorRadius", &this->MinorRadius, 1 }, { "halfHeight", &this->HalfHeight, 1 },
    { "radius1", &this->Radius1, 1 }, { "radius2", &this->Radius2, 1 },
    { "pointA", this->PointA, 3 }, { "pointB", this->PointB, 3 }, { "radii", this->Radii, 3 },
    { "normal", this->Normal, 3 }, { "offset", &this->Offset, 1 } };
  std::vector<Value> all(std::begin(values), std::end(values));
  for (const auto& p : this->Parameters)
  {
    all.push_back({ p.first.c_str(), p.second.first.data(), p.second.second });
  }
  for (const Value& v : all)
  {
    const int i = node->FindParameter(v.Name);
    if (i < 0 || node->GetParameterSize(i) != v.Size)
    {
      if (i >= 0 || this->Parameters.count(v.Name))
      {
        error = this->NodeType + " has no " + std::to_string(v.Size) + "-component parameter \"" +
          v.Name + "\"";
        return nullptr;
      }
      continue;
    }
    const bool ok = v.Size == 3 ? node->SetParameter(v.Name, v.V[0], v.V[1], v.V[2])
                                : node->SetParameter(v.Name, v.V[0]);
    if (!ok)
    {
      error = this->NodeType + "." + v.Name + ": must be " +
        vtkSDFNode::GetConstraintDescription(node->GetParameterConstraint(i));
      return nullptr;
    }
  }
  if (this->UseColor)
  {
    node->SetColor(this->Color[0], this->Color[1], this->Color[2]);
  }
  node->RemoveObserver(quiet);
  node->Register(nullptr);
  return node;
}

//------------------------------------------------------------------------------
void vtkSDFPrimitiveSource::StoreParameter(
  const char* name, const std::array<double, 3>& v, int size)
{
  if (!name)
  {
    return;
  }
  auto& entry = this->Parameters[name];
  if (entry.first != v || entry.second != size)
  {
    entry = { v, size };
    this->Modified();
  }
}

void vtkSDFPrimitiveSource::SetParameter(const char* name, double v)
{
  this->StoreParameter(name, { v, 0.0, 0.0 }, 1);
}

void vtkSDFPrimitiveSource::SetParameter(const char* name, double x, double y, double z)
{
  this->StoreParameter(name, { x, y, z }, 3);
}

void vtkSDFPrimitiveSource::ClearParameters()
{
  if (!this->Parameters.empty())
  {
    this->Parameters.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkSDFPrimitiveSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFPrimitiveSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  std::string error;
  vtkSmartPointer<vtkSDFNode> node = vtk::TakeSmartPointer(this->CreateNode(error));
  if (!node)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  // A primitive has no expressions; the time is only passed along for the filters.
  double time = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (!vtkSDFFieldData::MakeProxy(node, time, this->ProxyBounds, piece, pieces, output, error))
  {
    vtkErrorMacro(<< this->NodeType << ": " << error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFPrimitiveSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto vec = [&os](const char* name, const double* v)
  { os << name << ": " << v[0] << ", " << v[1] << ", " << v[2] << "\n"; };
  os << indent << "NodeType: " << this->NodeType << "\n";
  os << indent;
  vec("Center", this->Center);
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent;
  vec("Size", this->Size);
  os << indent << "MajorRadius: " << this->MajorRadius << "\n";
  os << indent << "MinorRadius: " << this->MinorRadius << "\n";
  os << indent << "HalfHeight: " << this->HalfHeight << "\n";
  os << indent << "Radius1: " << this->Radius1 << "\n";
  os << indent << "Radius2: " << this->Radius2 << "\n";
  os << indent;
  vec("PointA", this->PointA);
  os << indent;
  vec("PointB", this->PointB);
  os << indent;
  vec("Radii", this->Radii);
  os << indent;
  vec("Normal", this->Normal);
  os << indent << "Offset: " << this->Offset << "\n";
  os << indent;
  vec("Color", this->Color);
  os << indent << "UseColor: " << this->UseColor << "\n";
  for (const auto& p : this->Parameters)
  {
    os << indent << "Parameter " << p.first << ":";
    for (int c = 0; c < p.second.second; ++c)
    {
      os << " " << p.second.first[static_cast<size_t>(c)];
    }
    os << "\n";
  }
  os << indent << "ProxyBounds: " << this->ProxyBounds[0] << ", " << this->ProxyBounds[1] << ", "
     << this->ProxyBounds[2] << ", " << this->ProxyBounds[3] << ", " << this->ProxyBounds[4] << ", "
     << this->ProxyBounds[5] << "\n";
}
