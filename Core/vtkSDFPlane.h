/**
 * @class   vtkSDFPlane
 * @brief   The half space below the plane dot(p, n) = offset, n the normalized normal (exact
 * distance; unbounded).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfPlane() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `normal` (vec3, a non-zero direction, normalized, default 0, 1, 0)
 *   - `offset` (float, any, default 0)
 *
 * JSON: `{"type": "plane", "normal": [0, 1, 0], "offset": 0}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfPlane.
 */
#ifndef vtkSDFPlane_h
#define vtkSDFPlane_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFPlane : public vtkSDFPrimitive
{
public:
  static vtkSDFPlane* New();
  vtkTypeMacro(vtkSDFPlane, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetNormal(double x, double y, double z) { this->SetParameter("normal", x, y, z); }
  void GetNormal(double v[3]) { this->GetParameterVector("normal", v); }
  void SetOffset(double v) { this->SetParameter("offset", v); }
  double GetOffset() { return this->GetParameter("offset"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFPlane();
  ~vtkSDFPlane() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFPlane(const vtkSDFPlane&) = delete;
  void operator=(const vtkSDFPlane&) = delete;
};

#endif
