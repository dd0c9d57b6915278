/**
 * @class   vtkSDFCone
 * @brief   Capped cone along Y about a centre: half height, radius1 at the bottom (y = -halfHeight)
 * and radius2 at the top (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `halfHeight` (float, positive, default 1.0)
 *   - `radius1` (float, non negative, default 1.0)
 *   - `radius2` (float, non negative, default 0.0)
 *
 * JSON: `{"type": "cone", "halfHeight": 1, "radius1": 1, "radius2": 0.2}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFCone_h
#define vtkSDFCone_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFCone : public vtkSDFNode
{
public:
  static vtkSDFCone* New();
  vtkTypeMacro(vtkSDFCone, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "cone"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetHalfHeight(double v) { this->SetParameter("halfHeight", v); }
  double GetHalfHeight() { return this->GetParameter("halfHeight"); }
  void SetRadius1(double v) { this->SetParameter("radius1", v); }
  double GetRadius1() { return this->GetParameter("radius1"); }
  void SetRadius2(double v) { this->SetParameter("radius2", v); }
  double GetRadius2() { return this->GetParameter("radius2"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFCone();
  ~vtkSDFCone() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFCone(const vtkSDFCone&) = delete;
  void operator=(const vtkSDFCone&) = delete;
};

#endif
