#include "vtkSDFSceneSource.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFText.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkSDFSceneSource);

//------------------------------------------------------------------------------
vtkSDFSceneSource::vtkSDFSceneSource()
{
  this->SetNumberOfInputPorts(0);
  this->TimeRange[0] = 0.0;
  this->TimeRange[1] = 2.0 * vtkMath::Pi();
}

//------------------------------------------------------------------------------
vtkSDFSceneSource::~vtkSDFSceneSource()
{
  this->SetFileName(nullptr);
  this->SetSDF(nullptr);
}

//------------------------------------------------------------------------------
void vtkSDFSceneSource::SetSDF(vtkSDFNode* node)
{
  // Not vtkSetObjectMacro: the SDF is a result, changing it must not modify the source.
  if (node)
  {
    node->Register(this);
  }
  if (this->SDF)
  {
    this->SDF->UnRegister(this);
  }
  this->SDF = node;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneSource::LoadScene()
{
  std::string text;
  // Errors of a file's scene name the file, in valid UTF-8 (Python gets a str).
  const std::string where = this->SceneText.empty() && this->FileName && *this->FileName
    ? sdftrace::ValidUTF8(this->FileName) + ": "
    : "";
  if (!this->SceneText.empty())
  {
    text = this->SceneText;
  }
  else if (this->FileName && *this->FileName)
  {
    const std::string unread = vtkSDFScene::ReadSceneText(this->FileName, text);
    if (!unread.empty())
    {
      this->LastError = where + unread;
      this->SetSDF(nullptr);
      this->LoadedText.clear();
      return false;
    }
  }
  else
  {
    text = vtkSDFDefaultScene::GetJSON();
  }
  // Files are re-read on every request but parsed only when their content changed.
  if (this->SDF && text == this->LoadedText)
  {
    return true;
  }
  this->SetSDF(nullptr);
  this->LoadedText.clear();

  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
  {
    this->LastError = where + "the scene is not a JSON object";
    return false;
  }
  if (doc.contains("sdf"))
  {
    vtkNew<vtkSDFScene> scene;
    // The scene reports its errors through GetLastError(); keep them off the output
    // window so that this source reports each failure once, under its own name.
    vtkNew<vtkCallbackCommand> quiet;
    scene->AddObserver(vtkCommand::ErrorEvent, quiet);
    if (!scene->ReadFromString(text))
    {
      this->LastError = where + scene->GetLastError();
      return false;
    }
    this->SceneTime = scene->GetTime();
    this->SetSDF(scene->GetSDF());
  }
  else
  {
    std::string error;
    vtkSDFNode* node = vtkSDFSceneIO::ReadNode(text, error);
    if (!node)
    {
      this->LastError = where + error;
      return false;
    }
    this->SceneTime = 0.0;
    this->SetSDF(node);
    node->Delete();
  }
  this->LoadedText = text;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneSource::IsTimeDependent()
{
  return this->LoadScene() && this->SDF->IsTimeDependent();
}

//------------------------------------------------------------------------------
bool vtkSDFSceneSource::GetAdvertisedTimeRange(double range[2])
{
  if (!(this->TimeRange[0] <= this->TimeRange[1]))
  {
    return false;
  }
  // The scene's time is the animation's first frame: the range keeps its length and
  // starts there, so ParaView opens the scene at the time the command line renders.
  const double start = this->UseSceneTime ? this->SceneTime : this->TimeRange[0];
  range[0] = start;
  range[1] = start + (this->TimeRange[1] - this->TimeRange[0]);
  return true;
}

//------------------------------------------------------------------------------
int vtkSDFSceneSource::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  // A failure is reported once, by RequestData.
  double range[2];
  if (this->LoadScene() && this->SDF->IsTimeDependent() && this->GetAdvertisedTimeRange(range))
  {
    outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
    if (this->NumberOfTimeSteps > 1)
    {
      std::vector<double> steps(static_cast<size_t>(this->NumberOfTimeSteps));
      for (int i = 0; i < this->NumberOfTimeSteps; ++i)
      {
        steps[i] = range[0] + (range[1] - range[0]) * i / (this->NumberOfTimeSteps - 1);
      }
      outInfo->Set(
        vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), this->NumberOfTimeSteps);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFSceneSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  output->Initialize();
  this->LastError.clear();
  if (!this->LoadScene())
  {
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  double time = this->UseSceneTime ? this->SceneTime : this->Time;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  std::string error;
  if (!sdftrace::pipeline::MakeRequestedProxy(
        this->SDF, time, this->ProxyBounds, outInfo, output, error))
  {
    this->LastError = error;
    vtkErrorMacro(<< error);
    return 0;
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFSceneSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "SceneText: " << (this->SceneText.empty() ? "(none)" : "(set)") << "\n";
  os << indent << "Time: " << this->Time << "\n";
  os << indent << "UseSceneTime: " << this->UseSceneTime << "\n";
  os << indent << "TimeRange: " << this->TimeRange[0] << ", " << this->TimeRange[1] << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "ProxyBounds:";
  for (double b : this->ProxyBounds)
  {
    os << " " << b;
  }
  os << "\n";
  os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
