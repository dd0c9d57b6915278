/**
 * @class   vtkSDFTwist
 * @brief   Twists its child about an axis through the origin by `rate` radians per unit
 *          length along it (the default scene's twist has rate = sin(4t)/10).
 *
 * The twist is not an isometry: in cylindrical coordinates its Jacobian is a shear of
 * size s = |rate| * r, whose largest singular value L = (s + sqrt(s^2 + 4)) / 2 is the
 * Lipschitz constant of the domain map at radius r. r is bounded by the child's bounds,
 * and the node is clamped to that region: value = max(child(twisted p) / L, distance to
 * the region) (sdfClampToRegion), 1-Lipschitz everywhere, a true distance bound, and at
 * least the distance to the region outside it. GetLocalLipschitz() is L. Outside the
 * child the value is raised to what the shear's constant at the point's own radius allows
 * (sdfTwistBound: for each radius rho >= r, min(child / L(rho), rho - r) bounds the
 * distance, and the value is their largest): still 1-Lipschitz and a distance bound, and
 * near the axis close to the child's value instead of a fraction 1 / L of it.
 *
 * One child. Parameters: `rate` (float, radians per unit length, default 0),
 * `axis` (vec3, default [0, 1, 0]).
 * JSON: `{"type": "twist", "rate": "sin(4*t)/10", "child": {"type": "roundedBox",
 * "size": [3, 20, 3], "radius": 0.5}}`
 */
#ifndef vtkSDFTwist_h
#define vtkSDFTwist_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFTwist : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFTwist, "twist");
  vtkSDFUnaryPointMapMacro();
  vtkSDFUnaryDistanceMapMacro();
  void ComputeDerivedValues(std::vector<float>& packed) override;
  int GetOwnEvaluationCost() override { return vtkSDFNode::GetCullingCost(); }

  // The axis is +Y: the frame is the identity, and its two products are skipped (they
  // would change no bit, the clamped point being finite).
  bool AxisIsY = false;

  // Distance of p from the axis.
  float AxisRadius(const glm::vec3& p) const;

public:
  double GetLocalLipschitz() override;

  ///@{
  /** Typed access to the parameters. */
  vtkSDFFloatParameterMacro(Rate, "rate");
  vtkSDFVec3ParameterMacro(Axis, "axis");
  ///@}
};

#endif
