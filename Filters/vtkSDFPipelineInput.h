/**
 * @file   vtkSDFPipelineInput.h
 * @brief  Private helpers of the SDFTrace::Filters algorithms that take their SDF either
 *         from SetSDF() or from the data object on an input port (vtkSDFSampler,
 *         vtkSDFMesher, vtkSDFMeshAccuracy, vtkSDFCombine, vtkSDFTransformFilter): which
 *         tree, at which time, and what the output carries on; and the proxy output of the
 *         algorithms that make an SDF (vtkSDFCombine, vtkSDFTransformFilter, vtkSDFSceneSource).
 *
 * The rules they share: SetSDF()'s tree takes precedence and is used at its own time;
 * otherwise the input's SDF (vtkSDFFieldData) is read at UPDATE_TIME_STEP of the request,
 * else at the time it carries ("SDFTime"). Each piece of the output needs the whole SDF,
 * so the input is asked for all of its data. An output computed from the input's SDF
 * carries that SDF on (its field arrays) and the time as DATA_TIME_STEP, so filters
 * downstream (mesh accuracy, the SDF Surface representation) still find it.
 */
#ifndef vtkSDFPipelineInput_h
#define vtkSDFPipelineInput_h

#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPolyData.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <string>

namespace sdftrace
{
namespace pipeline
{
/** The tree an algorithm runs on, and where it came from. */
struct InputSDF
{
  vtkSmartPointer<vtkSDFNode> Node; // null when there is neither SetSDF() nor an input
  bool FromInput = false;
  double Time = 0.0;       // the time the input's tree was read at
  bool HaveRegion = false; // the whole box stored with the input's SDF ("SDFBounds")
  double Region[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
};

/** The data object on port's first connection, or nullptr. */
inline vtkDataObject* GetInput(vtkInformationVector* port)
{
  return port->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(port, 0) : nullptr;
}

/** The time input's SDF is read at: the request's UPDATE_TIME_STEP, else input's "SDFTime". */
inline double RequestTime(vtkInformation* outInfo, vtkDataObject* input)
{
  double time = 0.0;
  if (outInfo && outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  else
  {
    vtkSDFFieldData::GetTime(input, time);
  }
  return time;
}

/**
 * own (SetSDF()'s tree) when set, else the SDF input carries at the request's time. False
 * with error when input has no readable SDF.
 */
inline bool Resolve(
  vtkSDFNode* own, vtkDataObject* input, vtkInformation* outInfo, InputSDF& sdf, std::string& error)
{
  sdf = InputSDF();
  if (own || !input)
  {
    sdf.Node = own;
    return true;
  }
  sdf.Time = RequestTime(outInfo, input);
  sdf.Node = vtk::TakeSmartPointer(vtkSDFFieldData::ReadNode(input, sdf.Time, error));
  if (!sdf.Node)
  {
    return false;
  }
  sdf.Node->SetTime(sdf.Time);
  sdf.FromInput = true;
  sdf.HaveRegion = vtkSDFFieldData::GetRegion(input, sdf.Region);
  return true;
}

/** Asks every connection of port for piece 0 of 1: all of the data. */
inline void RequestWholeInput(vtkInformationVector* port)
{
  for (int i = 0; i < port->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = port->GetInformationObject(i);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
}

/** When sdf came from input: its field arrays and time on output. */
inline void PassOn(const InputSDF& sdf, vtkDataObject* input, vtkDataObject* output)
{
  if (sdf.FromInput)
  {
    vtkSDFFieldData::PassSDF(input, output);
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), sdf.Time);
  }
}

/**
 * output as the proxy of node at time (vtkSDFFieldData::MakeProxy, within limit) for the
 * piece outInfo requests, with time as DATA_TIME_STEP. False with error on failure.
 */
inline bool MakeRequestedProxy(vtkSDFNode* node, double time, const double* limit,
  vtkInformation* outInfo, vtkPolyData* output, std::string& error)
{
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  if (!vtkSDFFieldData::MakeProxy(node, time, limit, piece, pieces, output, error))
  {
    return false;
  }
  output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return true;
}
}
}

#endif
