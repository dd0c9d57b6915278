/**
 * @class   vtkSDFEllipsoid
 * @brief   Ellipsoid about a centre with semi-axes `radii`: a distance bound (Lipschitz 1), not
 * exact.
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radii` (vec3, positive, default 1, 0.5, 0.25)
 *
 * JSON: `{"type": "ellipsoid", "radii": [2, 1, 0.5]}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFEllipsoid_h
#define vtkSDFEllipsoid_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFEllipsoid : public vtkSDFNode
{
public:
  static vtkSDFEllipsoid* New();
  vtkTypeMacro(vtkSDFEllipsoid, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "ellipsoid"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetRadii(double x, double y, double z) { this->SetParameter("radii", x, y, z); }
  void GetRadii(double v[3]);
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFEllipsoid();
  ~vtkSDFEllipsoid() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFEllipsoid(const vtkSDFEllipsoid&) = delete;
  void operator=(const vtkSDFEllipsoid&) = delete;
};

#endif
