/**
 * @class   vtkSDFNonUniformScale
 * @brief   Scales its child by `factors` per axis. F(p / s) has gradient up to L / min(s);
 * multiplied by min(s) it is a bound with the child Lipschitz constant.
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `factors` (vec3, positive, default 1, 1, 1)
 *
 * JSON: `{"type": "nonUniformScale", "factors": [2, 1, 0.5], "child": {"type": "sphere"}}`
 */
#ifndef vtkSDFNonUniformScale_h
#define vtkSDFNonUniformScale_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFNonUniformScale : public vtkSDFUnaryNode
{
public:
  static vtkSDFNonUniformScale* New();
  vtkTypeMacro(vtkSDFNonUniformScale, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "nonUniformScale"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetFactors(double x, double y, double z) { this->SetParameter("factors", x, y, z); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFNonUniformScale)
#endif

    protected : vtkSDFNonUniformScale();
  ~vtkSDFNonUniformScale() override = default;

#ifndef __VTK_WRAP__
  glm::vec3 MapPoint(const glm::vec3& p) const override;
  void MapPoints(const glm::vec3* p, glm::vec3* q, int n) const override;
  float MapDistance(float d, const glm::vec3& p) const override;
  void MapDistances(float* d, const glm::vec3* p, int n) const override;
#endif
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override;
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override;
  void ComputeDerivedValues(std::vector<float>& packed) override;

private:
  vtkSDFNonUniformScale(const vtkSDFNonUniformScale&) = delete;
  void operator=(const vtkSDFNonUniformScale&) = delete;
};

#endif
