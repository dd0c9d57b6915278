/**
 * @class   vtkSDFSphere
 * @brief   Sphere of a given radius about a centre (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1.0)
 *
 * JSON: `{"type": "sphere", "center": [0, 5, 0], "radius": 3}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFSphere_h
#define vtkSDFSphere_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFSphere : public vtkSDFNode
{
public:
  static vtkSDFSphere* New();
  vtkTypeMacro(vtkSDFSphere, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "sphere"; }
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
  vtkSDFSphere();
  ~vtkSDFSphere() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFSphere(const vtkSDFSphere&) = delete;
  void operator=(const vtkSDFSphere&) = delete;
};

#endif
