#include "vtkSDFRound.h"

#include "vtkSDFUnaryDefinition.h"

vtkStandardNewMacro(vtkSDFRound);

//------------------------------------------------------------------------------
vtkSDFRound::vtkSDFRound()
{
  this->AddParameter("radius", 0.1, NON_NEGATIVE);
}

vtkSDFUnaryDistanceFunctionMacro(vtkSDFRound, sdfRound);
