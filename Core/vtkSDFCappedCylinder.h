/**
 * @class   vtkSDFCappedCylinder
 * @brief   Cylinder along Y about a centre, with a radius and a half height, closed by flat caps
 * (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1.0)
 *   - `halfHeight` (float, positive, default 1.0)
 *
 * JSON: `{"type": "cappedCylinder", "radius": 1, "halfHeight": 2}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFCappedCylinder_h
#define vtkSDFCappedCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFCappedCylinder : public vtkSDFNode
{
public:
  static vtkSDFCappedCylinder* New();
  vtkTypeMacro(vtkSDFCappedCylinder, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "cappedCylinder"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  void SetHalfHeight(double v) { this->SetParameter("halfHeight", v); }
  double GetHalfHeight() { return this->GetParameter("halfHeight"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFCappedCylinder();
  ~vtkSDFCappedCylinder() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFCappedCylinder(const vtkSDFCappedCylinder&) = delete;
  void operator=(const vtkSDFCappedCylinder&) = delete;
};

#endif
