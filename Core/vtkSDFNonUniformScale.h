/**
 * @class   vtkSDFNonUniformScale
 * @brief   Scales its child by `factors` per axis. F(p / s) has gradient up to L / min(s);
 * multiplied by min(s) it is a bound with the child Lipschitz constant.
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `factors` (vec3, positive, default 1, 1, 1)
 *
 * JSON: `{"type": "nonUniformScale", "factors": [2, 1, 0.5], "child": {"type": "sphere"}}`
 */
#ifndef vtkSDFNonUniformScale_h
#define vtkSDFNonUniformScale_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFNonUniformScale : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFNonUniformScale, "nonUniformScale");
  vtkSDFUnaryPointMapMacro();
  vtkSDFUnaryDistanceMapMacro();
  void ComputeDerivedValues(std::vector<float>& packed) override;

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Factors, "factors");
  ///@}
};

#endif
