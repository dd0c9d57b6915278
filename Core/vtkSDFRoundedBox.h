/**
 * @class   vtkSDFRoundedBox
 * @brief   A box with rounded edges: half sizes size grown by the rounding radius (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfRoundedBox() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *   - `radius` (float, non-negative, default 0.1)
 *
 * JSON: `{"type": "roundedBox", "size": [3, 20, 3], "radius": 0.5}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfRoundedBox.
 */
#ifndef vtkSDFRoundedBox_h
#define vtkSDFRoundedBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFRoundedBox : public vtkSDFPrimitive
{
public:
  static vtkSDFRoundedBox* New();
  vtkTypeMacro(vtkSDFRoundedBox, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetSize(double x, double y, double z) { this->SetParameter("size", x, y, z); }
  void GetSize(double v[3]) { this->GetParameterVector("size", v); }
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFRoundedBox();
  ~vtkSDFRoundedBox() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFRoundedBox(const vtkSDFRoundedBox&) = delete;
  void operator=(const vtkSDFRoundedBox&) = delete;
};

#endif
