/**
 * @class   vtkSDFOnion
 * @brief   Turns its child into a shell of half thickness `thickness` (|d| - th).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `thickness` (float, positive, default 0.1)
 *
 * JSON: `{"type": "onion", "thickness": 0.1, "child": {"type": "sphere"}}`
 */
#ifndef vtkSDFOnion_h
#define vtkSDFOnion_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFOnion : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFOnion, "onion");
  vtkSDFUnaryDistanceMapMacro();

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFFloatParameterMacro(Thickness, "thickness");
  ///@}
};

#endif
