/**
 * @class   vtkSDFCappedCylinder
 * @brief   A cylinder along Y about a centre, of a radius and a half height (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCappedCylinder() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *   - `halfHeight` (float, positive, default 1)
 *
 * JSON: `{"type": "cappedCylinder", "radius": 1, "halfHeight": 2}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCappedCylinder.
 */
#ifndef vtkSDFCappedCylinder_h
#define vtkSDFCappedCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCappedCylinder : public vtkSDFPrimitive
{
public:
  static vtkSDFCappedCylinder* New();
  vtkTypeMacro(vtkSDFCappedCylinder, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  void SetHalfHeight(double v) { this->SetParameter("halfHeight", v); }
  double GetHalfHeight() { return this->GetParameter("halfHeight"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFCappedCylinder();
  ~vtkSDFCappedCylinder() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFCappedCylinder(const vtkSDFCappedCylinder&) = delete;
  void operator=(const vtkSDFCappedCylinder&) = delete;
};

#endif
