#include "vtkSDFParticleSimulator.h"

//------------------------------------------------------------------------------
void vtkSDFParticleSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfBalls: " << this->NumberOfBalls << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
