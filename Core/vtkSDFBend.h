/**
 * @class   vtkSDFBend
 * @brief   Bends its child in the XY plane: the child is rotated about Z by the angle
 *          `rate` * x (rotate the result for other planes).
 *
 * The domain map q = R(-k x) (x, y) has a Jacobian of norm at most 1 + |k| rho, rho the
 * distance from the Z axis. rho is bounded over the region the child's bounds give, the
 * node is clamped to that region, and its value max(child(bent p) / L, distance to the
 * region) with L = 1 + |k| rho_max (GetLocalLipschitz()) is a 1-Lipschitz distance bound,
 * at least the distance to the region outside it.
 *
 * One child. Parameter: `rate` (float, radians per unit length, default 0).
 * JSON: `{"type": "bend", "rate": 0.2, "child": {"type": "box", "size": [4, 0.5, 0.5]}}`
 */
#ifndef vtkSDFBend_h
#define vtkSDFBend_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFBend : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFBend, "bend");
  vtkSDFUnaryPointMapMacro();
  vtkSDFUnaryDistanceMapMacro();
  void ComputeDerivedValues(std::vector<float>& packed) override;
  int GetOwnEvaluationCost() override { return vtkSDFNode::GetCullingCost(); }

public:
  double GetLocalLipschitz() override;

  ///@{
  /** Typed access to the parameters. */
  vtkSDFFloatParameterMacro(Rate, "rate");
  ///@}
};

#endif
