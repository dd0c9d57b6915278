/**
 * @class   vtkSDFTorus
 * @brief   A torus about the Y axis: majorRadius from the centre to the tube centre, minorRadius of
 * the tube (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfTorus() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `majorRadius` (float, positive, default 1)
 *   - `minorRadius` (float, positive, default 0.25)
 *
 * JSON: `{"type": "torus", "majorRadius": 5, "minorRadius": 3}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfTorus.
 */
#ifndef vtkSDFTorus_h
#define vtkSDFTorus_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFTorus : public vtkSDFPrimitive
{
public:
  static vtkSDFTorus* New();
  vtkTypeMacro(vtkSDFTorus, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]) { this->GetParameterVector("center", v); }
  void SetMajorRadius(double v) { this->SetParameter("majorRadius", v); }
  double GetMajorRadius() { return this->GetParameter("majorRadius"); }
  void SetMinorRadius(double v) { this->SetParameter("minorRadius", v); }
  double GetMinorRadius() { return this->GetParameter("minorRadius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFTorus();
  ~vtkSDFTorus() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFTorus(const vtkSDFTorus&) = delete;
  void operator=(const vtkSDFTorus&) = delete;
};

#endif
