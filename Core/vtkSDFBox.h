/**
 * @class   vtkSDFBox
 * @brief   An axis-aligned box about a centre; size holds its half sizes (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfBox() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *
 * JSON: `{"type": "box", "center": [0, 0, 0], "size": [1, 2, 3]}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfBox.
 */
#ifndef vtkSDFBox_h
#define vtkSDFBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFBox : public vtkSDFPrimitive
{
public:
  static vtkSDFBox* New();
  vtkTypeMacro(vtkSDFBox, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetSize(double x, double y, double z) { this->SetParameter("size", x, y, z); }
  void GetSize(double v[3]) { this->GetParameterVector("size", v); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFBox();
  ~vtkSDFBox() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFBox(const vtkSDFBox&) = delete;
  void operator=(const vtkSDFBox&) = delete;
};

#endif
