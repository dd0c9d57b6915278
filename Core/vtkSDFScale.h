/**
 * @class   vtkSDFScale
 * @brief   Scales its child uniformly by `factor`: s * F(p / s) (exact where the child is).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `factor` (float, positive, default 1.0)
 *
 * JSON: `{"type": "scale", "factor": 2, "child": {"type": "torus"}}`
 */
#ifndef vtkSDFScale_h
#define vtkSDFScale_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFScale : public vtkSDFUnaryNode
{
public:
  static vtkSDFScale* New();
  vtkTypeMacro(vtkSDFScale, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "scale"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetFactor(double v) { this->SetParameter("factor", v); }
  double GetFactor() { return this->GetParameter("factor"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFScale)
#endif

protected:
  vtkSDFScale();
  ~vtkSDFScale() override = default;

#ifndef __VTK_WRAP__
  glm::vec3 MapPoint(const glm::vec3& p) const override;
  void MapPoints(const glm::vec3* p, glm::vec3* q, int n) const override;
  float MapDistance(float d, const glm::vec3& p) const override;
  void MapDistances(float* d, const glm::vec3* p, int n) const override;
#endif
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override;
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override;

private:
  vtkSDFScale(const vtkSDFScale&) = delete;
  void operator=(const vtkSDFScale&) = delete;
};

#endif
