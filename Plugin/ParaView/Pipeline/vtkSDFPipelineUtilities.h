/**
 * @file   vtkSDFPipelineUtilities.h
 * @brief  Private helpers of the SDFTrace::ParaViewPipeline filters: the time of a
 *         request and the SDF of an input, and passing the SDF arrays along.
 */
#ifndef vtkSDFPipelineUtilities_h
#define vtkSDFPipelineUtilities_h

#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>

namespace sdftrace_pipeline
{
/** UPDATE_TIME_STEP of outInfo, else the SDF time of input, else 0. */
inline double RequestTime(vtkInformation* outInfo, vtkDataObject* input)
{
  double time = 0.0;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  else
  {
    vtkSDFFieldData::GetTime(input, time);
  }
  return time;
}

/** The SDF input carries, at time; nullptr with error set when there is none. */
inline vtkSmartPointer<vtkSDFNode> ReadSDF(vtkDataObject* input, double time, std::string& error)
{
  vtkSmartPointer<vtkSDFNode> node =
    vtkSmartPointer<vtkSDFNode>::Take(vtkSDFFieldData::ReadNode(input, time, error));
  if (node)
  {
    node->Update();
  }
  return node;
}

/** Copies the "SDF" and "SDFTime" arrays of input's SDF onto output's field data. */
inline void PassSDF(vtkDataObject* input, vtkDataObject* output)
{
  vtkDataObject* from = vtkSDFFieldData::FindSDFData(input);
  if (!from)
  {
    return;
  }
  for (const char* name :
    { vtkSDFFieldData::GetSDFArrayName(), vtkSDFFieldData::GetTimeArrayName() })
  {
    if (vtkAbstractArray* a = from->GetFieldData()->GetAbstractArray(name))
    {
      output->GetFieldData()->AddArray(a);
    }
  }
}
}

#endif
