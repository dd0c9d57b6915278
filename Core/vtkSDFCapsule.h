/**
 * @class   vtkSDFCapsule
 * @brief   Capsule: the points within a radius of the segment from pointA to pointB (exact
 * distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `pointA` (vec3, any, default 0, -1, 0)
 *   - `pointB` (vec3, any, default 0, 1, 0)
 *   - `radius` (float, positive, default 0.5)
 *
 * JSON: `{"type": "capsule", "pointA": [0, -1, 0], "pointB": [0, 1, 0], "radius": 0.5}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFCapsule_h
#define vtkSDFCapsule_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFCapsule : public vtkSDFNode
{
public:
  static vtkSDFCapsule* New();
  vtkTypeMacro(vtkSDFCapsule, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "capsule"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetPointA(double x, double y, double z) { this->SetParameter("pointA", x, y, z); }
  void GetPointA(double v[3]);
  void SetPointB(double x, double y, double z) { this->SetParameter("pointB", x, y, z); }
  void GetPointB(double v[3]);
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFCapsule();
  ~vtkSDFCapsule() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFCapsule(const vtkSDFCapsule&) = delete;
  void operator=(const vtkSDFCapsule&) = delete;
};

#endif
