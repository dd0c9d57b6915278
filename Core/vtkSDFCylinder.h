/**
 * @class   vtkSDFCylinder
 * @brief   Infinite cylinder along Y through a centre (exact distance; unbounded, for CSG and for
 * vtkCylinder).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1.0)
 *
 * JSON: `{"type": "cylinder", "center": [0, 0, 0], "radius": 1}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFCylinder_h
#define vtkSDFCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFCylinder : public vtkSDFNode
{
public:
  static vtkSDFCylinder* New();
  vtkTypeMacro(vtkSDFCylinder, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "cylinder"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFCylinder();
  ~vtkSDFCylinder() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFCylinder(const vtkSDFCylinder&) = delete;
  void operator=(const vtkSDFCylinder&) = delete;
};

#endif
