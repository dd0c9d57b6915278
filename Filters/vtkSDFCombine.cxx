#include "vtkSDFCombine.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFNodeFactory.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFCombine);

//------------------------------------------------------------------------------
vtkSDFCombine::vtkSDFCombine() = default;

//------------------------------------------------------------------------------
const char* vtkSDFCombine::GetOperationAsString(int operation)
{
  switch (operation)
  {
    case UNION:
      return "union";
    case INTERSECTION:
      return "intersection";
    case DIFFERENCE:
      return "difference";
    case SMOOTH_UNION:
      return "smoothUnion";
    case SMOOTH_INTERSECTION:
      return "smoothIntersection";
    case SMOOTH_DIFFERENCE:
      return "smoothDifference";
    case BLEND:
      return "blend";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkSDFCombine::FillInputPortInformation(int, vtkInformation* info)
{
  // Any data set or composite carrying the field arrays; the geometry is not used.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_REPEATABLE(), 1);
  return 1;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFCombine::Combine(const std::vector<vtkSDFNode*>& children, std::string& error)
{
  const int op = this->Operation;
  if (op == BLEND && children.size() != 2)
  {
    error = "blend needs exactly two inputs, got " + std::to_string(children.size());
    return nullptr;
  }
  vtkSmartPointer<vtkSDFNode> node =
    vtk::TakeSmartPointer(vtkSDFNodeFactory::CreateNode(GetOperationAsString(op)));
  if (!node)
  {
    error = "unknown operation";
    return nullptr;
  }
  vtkNew<vtkCallbackCommand> quiet;
  node->AddObserver(vtkCommand::ErrorEvent, quiet);
  const bool smooth = op == SMOOTH_UNION || op == SMOOTH_INTERSECTION || op == SMOOTH_DIFFERENCE;
  bool ok = true;
  std::string what;
  if (smooth)
  {
    what = "radius";
    ok = this->RadiusExpression.empty()
      ? node->SetParameter("radius", this->Radius)
      : node->SetParameterExpression("radius", 0, this->RadiusExpression.c_str());
  }
  else if (op == BLEND)
  {
    what = "factor";
    ok = this->FactorExpression.empty()
      ? node->SetParameter("factor", this->Factor)
      : node->SetParameterExpression("factor", 0, this->FactorExpression.c_str());
  }
  node->RemoveObserver(quiet);
  if (!ok)
  {
    const int i = node->FindParameter(what.c_str());
    error = std::string(GetOperationAsString(op)) + "." + what + ": must be " +
      vtkSDFNode::GetConstraintDescription(node->GetParameterConstraint(i)) +
      " (or a valid expression)";
    return nullptr;
  }

  const bool binary = op == DIFFERENCE || op == SMOOTH_DIFFERENCE;
  if (binary && children.size() > 2)
  {
    // a - (b U c U ...): the first input minus all the others.
    node->AddChild(children[0]);
    vtkSmartPointer<vtkSDFNode> rest =
      vtk::TakeSmartPointer(vtkSDFNodeFactory::CreateNode("union"));
    for (size_t i = 1; i < children.size(); ++i)
    {
      rest->AddChild(children[i]);
    }
    node->AddChild(rest);
  }
  else if (binary && children.size() == 1)
  {
    error = std::string(GetOperationAsString(op)) + " needs at least two inputs";
    return nullptr;
  }
  else
  {
    for (vtkSDFNode* c : children)
    {
      node->AddChild(c);
    }
  }
  node->Register(nullptr);
  return node;
}

//------------------------------------------------------------------------------
int vtkSDFCombine::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  const int n = inputVector[0]->GetNumberOfInformationObjects();
  if (n < 1)
  {
    vtkErrorMacro(<< "No input");
    return 0;
  }

  const double time =
    sdftrace::pipeline::RequestTime(outInfo, vtkDataObject::GetData(inputVector[0], 0));

  std::vector<vtkSmartPointer<vtkSDFNode>> owned;
  std::vector<vtkSDFNode*> children;
  double region[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  for (int i = 0; i < n; ++i)
  {
    vtkDataObject* in = vtkDataObject::GetData(inputVector[0], i);
    std::string error;
    vtkSDFNode* node = vtkSDFFieldData::ReadNode(in, time, error);
    if (!node)
    {
      vtkErrorMacro(<< "Input " << i << ": " << error);
      return 0;
    }
    owned.push_back(vtk::TakeSmartPointer(node));
    children.push_back(node);
    double b[6];
    if (vtkSDFFieldData::GetRegion(in, b))
    {
      for (int k = 0; k < 3; ++k)
      {
        const bool first = region[0] > region[1];
        region[2 * k] = first ? b[2 * k] : std::min(region[2 * k], b[2 * k]);
        region[2 * k + 1] = first ? b[2 * k + 1] : std::max(region[2 * k + 1], b[2 * k + 1]);
      }
    }
  }

  std::string error;
  vtkSmartPointer<vtkSDFNode> node = vtk::TakeSmartPointer(this->Combine(children, error));
  if (!node)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  node->SetTime(time);
  double b[6];
  // The inputs' regions stand in for an unbounded result only: as a limit they would
  // cut what a smooth union adds beyond its inputs' boxes.
  const bool userBox = this->ProxyBounds[0] <= this->ProxyBounds[1];
  const double* limit = (node->ComputeBounds(b) || userBox) ? this->ProxyBounds : region;
  if (!sdftrace::pipeline::MakeRequestedProxy(node, time, limit, outInfo, output, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFCombine::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Operation: " << GetOperationAsString(this->Operation) << "\n";
  os << indent << "Radius: " << this->Radius << "\n";
  os << indent << "RadiusExpression: " << this->RadiusExpression << "\n";
  os << indent << "Factor: " << this->Factor << "\n";
  os << indent << "FactorExpression: " << this->FactorExpression << "\n";
  os << indent << "ProxyBounds: " << this->ProxyBounds[0] << ", " << this->ProxyBounds[1] << ", "
     << this->ProxyBounds[2] << ", " << this->ProxyBounds[3] << ", " << this->ProxyBounds[4] << ", "
     << this->ProxyBounds[5] << "\n";
}
