/**
 * @class   vtkSDFRotate
 * @brief   Rotates its child by `angle` degrees about `axis` through the origin (isometry: exact).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `axis` (vec3, any, default 0, 1, 0)
 *   - `angle` (float, any, default 0.0)
 *
 * JSON: `{"type": "rotate", "axis": [0, 0, 1], "angle": 45, "child": {"type": "box"}}`
 */
#ifndef vtkSDFRotate_h
#define vtkSDFRotate_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFRotate : public vtkSDFUnaryNode
{
public:
  static vtkSDFRotate* New();
  vtkTypeMacro(vtkSDFRotate, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "rotate"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetAxis(double x, double y, double z) { this->SetParameter("axis", x, y, z); }
  void SetAngle(double v) { this->SetParameter("angle", v); }
  double GetAngle() { return this->GetParameter("angle"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFRotate)
#endif

protected:
  vtkSDFRotate();
  ~vtkSDFRotate() override = default;

#ifndef __VTK_WRAP__
  glm::vec3 MapPoint(const glm::vec3& p) const override;
  void MapPoints(const glm::vec3* p, glm::vec3* q, int n) const override;
#endif
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override;
  void ComputeDerivedValues(std::vector<float>& packed) override;

private:
  vtkSDFRotate(const vtkSDFRotate&) = delete;
  void operator=(const vtkSDFRotate&) = delete;
};

#endif
