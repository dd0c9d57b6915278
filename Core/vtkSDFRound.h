/**
 * @class   vtkSDFRound
 * @brief   Rounds its child: the surface grown outward by `radius` (d - r; exact where the child
 * is).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `radius` (float, non negative, default 0.1)
 *
 * JSON: `{"type": "round", "radius": 0.2, "child": {"type": "box"}}`
 */
#ifndef vtkSDFRound_h
#define vtkSDFRound_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFRound : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFRound, "round");
  vtkSDFUnaryDistanceMapMacro();

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
