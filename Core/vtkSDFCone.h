/**
 * @class   vtkSDFCone
 * @brief   A capped cone along Y about a centre: radius1 at the bottom (y = -halfHeight), radius2
 * at the top (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCappedCone() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `halfHeight` (float, positive, default 1)
 *   - `radius1` (float, non-negative, default 1)
 *   - `radius2` (float, non-negative, default 0)
 *
 * JSON: `{"type": "cone", "halfHeight": 1, "radius1": 1, "radius2": 0.2}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCappedCone.
 */
#ifndef vtkSDFCone_h
#define vtkSDFCone_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCone : public vtkSDFPrimitive
{
public:
  static vtkSDFCone* New();
  vtkTypeMacro(vtkSDFCone, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetHalfHeight(double v) { this->SetParameter("halfHeight", v); }
  double GetHalfHeight() { return this->GetParameter("halfHeight"); }
  void SetRadius1(double v) { this->SetParameter("radius1", v); }
  double GetRadius1() { return this->GetParameter("radius1"); }
  void SetRadius2(double v) { this->SetParameter("radius2", v); }
  double GetRadius2() { return this->GetParameter("radius2"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFCone();
  ~vtkSDFCone() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFCone(const vtkSDFCone&) = delete;
  void operator=(const vtkSDFCone&) = delete;
};

#endif
