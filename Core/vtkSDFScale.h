/**
 * @class   vtkSDFScale
 * @brief   Scales its child uniformly by `factor`: s * F(p / s) (exact where the child is).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `factor` (float, positive, default 1.0)
 *
 * JSON: `{"type": "scale", "factor": 2, "child": {"type": "torus"}}`
 */
#ifndef vtkSDFScale_h
#define vtkSDFScale_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFScale : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFScale, "scale");
  vtkSDFUnaryPointMapMacro();
  vtkSDFUnaryDistanceMapMacro();

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFFloatParameterMacro(Factor, "factor");
  ///@}
};

#endif
