#include "vtkSDFTransformFilter.h"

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

vtkStandardNewMacro(vtkSDFTransformFilter);

//------------------------------------------------------------------------------
const char* vtkSDFTransformFilter::GetOperationAsString(int operation)
{
  switch (operation)
  {
    case TRANSLATE:
      return "translate";
    case ROTATE:
      return "rotate";
    case SCALE:
      return "scale";
    case NON_UNIFORM_SCALE:
      return "nonUniformScale";
    case TWIST:
      return "twist";
    case BEND:
      return "bend";
    case ROUND:
      return "round";
    case ONION:
      return "onion";
    default:
      return "unknown";
  }
}

//------------------------------------------------------------------------------
int vtkSDFTransformFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

//------------------------------------------------------------------------------
vtkSDFNode* vtkSDFTransformFilter::Wrap(vtkSDFNode* child, std::string& error)
{
  const char* type = GetOperationAsString(this->Operation);
  vtkSmartPointer<vtkSDFNode> node = vtk::TakeSmartPointer(vtkSDFNodeFactory::CreateNode(type));
  if (!node)
  {
    error = "unknown operation";
    return nullptr;
  }
  // Rejected values are reported below, once, as this filter's error.
  vtkNew<vtkCallbackCommand> quiet;
  node->AddObserver(vtkCommand::ErrorEvent, quiet);

  // The vector parameter (if any) and the scalar one the Expression may replace.
  const char* vectorName = nullptr;
  const double* vector = nullptr;
  const char* scalarName = nullptr;
  double scalar = 0.0;
  switch (this->Operation)
  {
    case TRANSLATE:
      vectorName = "offset";
      vector = this->Translation;
      break;
    case ROTATE:
      vectorName = "axis";
      vector = this->RotationAxis;
      scalarName = "angle";
      scalar = this->RotationAngle;
      break;
    case SCALE:
      scalarName = "factor";
      scalar = this->ScaleFactor;
      break;
    case NON_UNIFORM_SCALE:
      vectorName = "factors";
      vector = this->ScaleFactors;
      break;
    case TWIST:
      vectorName = "axis";
      vector = this->TwistAxis;
      scalarName = "rate";
      scalar = this->TwistRate;
      break;
    case BEND:
      scalarName = "rate";
      scalar = this->BendRate;
      break;
    case ROUND:
      scalarName = "radius";
      scalar = this->RoundRadius;
      break;
    case ONION:
      scalarName = "thickness";
      scalar = this->OnionThickness;
      break;
    default:
      break;
  }
  auto fail = [&](const char* name)
  {
    const int i = node->FindParameter(name);
    error = std::string(type) + "." + name + ": must be " +
      vtkSDFNode::GetConstraintDescription(node->GetParameterConstraint(i)) +
      (scalarName && !this->Expression.empty() ? " (or a valid expression)" : "");
    return nullptr;
  };
  if (vectorName && !node->SetParameter(vectorName, vector[0], vector[1], vector[2]))
  {
    return fail(vectorName);
  }
  if (vectorName && (this->Operation == ROTATE || this->Operation == TWIST) && vector[0] == 0.0 &&
    vector[1] == 0.0 && vector[2] == 0.0)
  {
    error = std::string(type) + ".axis: must not be the zero vector";
    return nullptr;
  }
  if (scalarName)
  {
    const bool ok = this->Expression.empty()
      ? node->SetParameter(scalarName, scalar)
      : node->SetParameterExpression(scalarName, 0, this->Expression.c_str());
    if (!ok)
    {
      return fail(scalarName);
    }
  }
  else if (!this->Expression.empty())
  {
    error = std::string(type) + " has no scalar parameter for the expression \"" +
      this->Expression + "\"";
    return nullptr;
  }
  node->RemoveObserver(quiet);
  node->AddChild(child);
  node->Register(nullptr);
  return node;
}

//------------------------------------------------------------------------------
int vtkSDFTransformFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);

  const double time = sdftrace::pipeline::RequestTime(outInfo, input);
  std::string error;
  vtkSmartPointer<vtkSDFNode> child =
    vtk::TakeSmartPointer(vtkSDFFieldData::ReadNode(input, time, error));
  if (!child)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkSmartPointer<vtkSDFNode> node = vtk::TakeSmartPointer(this->Wrap(child, error));
  if (!node)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  node->SetTime(time);
  double b[6];
  double region[6];
  const bool userBox = this->ProxyBounds[0] <= this->ProxyBounds[1];
  const double* limit = this->ProxyBounds;
  if (!node->ComputeBounds(b) && !userBox && vtkSDFFieldData::GetRegion(input, region))
  {
    limit = region;
  }
  if (!sdftrace::pipeline::MakeRequestedProxy(node, time, limit, outInfo, output, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFTransformFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto vec = [&](const char* name, const double* v)
  { os << indent << name << ": " << v[0] << ", " << v[1] << ", " << v[2] << "\n"; };
  os << indent << "Operation: " << GetOperationAsString(this->Operation) << "\n";
  vec("Translation", this->Translation);
  vec("RotationAxis", this->RotationAxis);
  os << indent << "RotationAngle: " << this->RotationAngle << "\n";
  os << indent << "ScaleFactor: " << this->ScaleFactor << "\n";
  vec("ScaleFactors", this->ScaleFactors);
  vec("TwistAxis", this->TwistAxis);
  os << indent << "TwistRate: " << this->TwistRate << "\n";
  os << indent << "BendRate: " << this->BendRate << "\n";
  os << indent << "RoundRadius: " << this->RoundRadius << "\n";
  os << indent << "OnionThickness: " << this->OnionThickness << "\n";
  os << indent << "Expression: " << this->Expression << "\n";
  os << indent << "ProxyBounds: " << this->ProxyBounds[0] << ", " << this->ProxyBounds[1] << ", "
     << this->ProxyBounds[2] << ", " << this->ProxyBounds[3] << ", " << this->ProxyBounds[4] << ", "
     << this->ProxyBounds[5] << "\n";
}
