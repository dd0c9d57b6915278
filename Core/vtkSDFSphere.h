/**
 * @class   vtkSDFSphere
 * @brief   A sphere of a given radius about a centre (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfSphere() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *
 * JSON: `{"type": "sphere", "center": [0, 5, 0], "radius": 3}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfSphere.
 */
#ifndef vtkSDFSphere_h
#define vtkSDFSphere_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFSphere : public vtkSDFPrimitive
{
public:
  static vtkSDFSphere* New();
  vtkTypeMacro(vtkSDFSphere, vtkSDFPrimitive);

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
  vtkSDFSphere();
  ~vtkSDFSphere() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFSphere(const vtkSDFSphere&) = delete;
  void operator=(const vtkSDFSphere&) = delete;
};

#endif
