/**
 * @class   vtkSDFTorus
 * @brief   Torus in the XZ plane about a centre: major radius (centre to tube centre) and minor
 * (tube) radius (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `majorRadius` (float, positive, default 1.0)
 *   - `minorRadius` (float, positive, default 0.25)
 *
 * JSON: `{"type": "torus", "majorRadius": 5, "minorRadius": 3}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFTorus_h
#define vtkSDFTorus_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFTorus : public vtkSDFNode
{
public:
  static vtkSDFTorus* New();
  vtkTypeMacro(vtkSDFTorus, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "torus"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetMajorRadius(double v) { this->SetParameter("majorRadius", v); }
  double GetMajorRadius() { return this->GetParameter("majorRadius"); }
  void SetMinorRadius(double v) { this->SetParameter("minorRadius", v); }
  double GetMinorRadius() { return this->GetParameter("minorRadius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFTorus();
  ~vtkSDFTorus() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFTorus(const vtkSDFTorus&) = delete;
  void operator=(const vtkSDFTorus&) = delete;
};

#endif
