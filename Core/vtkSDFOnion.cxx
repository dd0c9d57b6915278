#include "vtkSDFOnion.h"

#include "vtkSDFUnaryDefinition.h"

vtkStandardNewMacro(vtkSDFOnion);

//------------------------------------------------------------------------------
vtkSDFOnion::vtkSDFOnion()
{
  this->AddParameter("thickness", 0.1, POSITIVE);
}

vtkSDFUnaryDistanceFunctionMacro(vtkSDFOnion, sdfOnion);
