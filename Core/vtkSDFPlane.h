/**
 * @class   vtkSDFPlane
 * @brief   Half space below the plane dot(p, n) = offset, n the normalized `normal` (exact
 * distance; unbounded).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `normal` (vec3, any, default 0, 1, 0)
 *   - `offset` (float, any, default 0.0)
 *
 * JSON: `{"type": "plane", "normal": [0, 1, 0], "offset": 0}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFPlane_h
#define vtkSDFPlane_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFPlane : public vtkSDFNode
{
public:
  static vtkSDFPlane* New();
  vtkTypeMacro(vtkSDFPlane, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "plane"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetNormal(double x, double y, double z) { this->SetParameter("normal", x, y, z); }
  void GetNormal(double v[3]);
  void SetOffset(double v) { this->SetParameter("offset", v); }
  double GetOffset() { return this->GetParameter("offset"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFPlane();
  ~vtkSDFPlane() override = default;
  void ComputeDerivedValues(std::vector<float>& packed) override;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFPlane(const vtkSDFPlane&) = delete;
  void operator=(const vtkSDFPlane&) = delete;
};

#endif
