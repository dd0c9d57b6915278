#include "vtkSDFParticlePipelineFilter.h"

#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkSDFParticlePipelineFilter);

//------------------------------------------------------------------------------
int vtkSDFParticlePipelineFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  // Port 0 here is the superclass's SDF port (1), port 1 its seed port (0).
  return this->Superclass::FillInputPortInformation(port == 0 ? 1 : 0, info);
}

//------------------------------------------------------------------------------
vtkTypeBool vtkSDFParticlePipelineFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformationVector* swapped[2] = { inputVector[1], inputVector[0] };
  return this->Superclass::ProcessRequest(request, swapped, outputVector);
}

//------------------------------------------------------------------------------
void vtkSDFParticlePipelineFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Ports: 0 the SDF, 1 the seeds\n";
}
