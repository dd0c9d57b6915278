/**
 * @class   vtkSDFRotate
 * @brief   Rotates its child by `angle` degrees about `axis` through the origin (isometry: exact).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `axis` (vec3, any, default 0, 1, 0)
 *   - `angle` (float, any, default 0.0)
 *
 * JSON: `{"type": "rotate", "axis": [0, 0, 1], "angle": 45, "child": {"type": "box"}}`
 */
#ifndef vtkSDFRotate_h
#define vtkSDFRotate_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFRotate : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFRotate, "rotate");
  vtkSDFUnaryPointMapMacro();
  void ComputeDerivedValues(std::vector<float>& packed) override;

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Axis, "axis");
  vtkSDFFloatParameterMacro(Angle, "angle");
  ///@}
};

#endif
