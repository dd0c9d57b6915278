/**
 * @class   vtkSDFCylinder
 * @brief   An infinite cylinder along Y through a centre (exact distance; unbounded).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfInfiniteCylinder() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *
 * JSON: `{"type": "cylinder", "center": [0, 0, 0], "radius": 1}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfInfiniteCylinder.
 */
#ifndef vtkSDFCylinder_h
#define vtkSDFCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCylinder : public vtkSDFPrimitive
{
public:
  static vtkSDFCylinder* New();
  vtkTypeMacro(vtkSDFCylinder, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFCylinder();
  ~vtkSDFCylinder() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFCylinder(const vtkSDFCylinder&) = delete;
  void operator=(const vtkSDFCylinder&) = delete;
};

#endif
