/**
 * @class   vtkSDFSmoothIntersection
 * @brief   Smooth intersection of one or more children with blend radius `radius` (a bound).
 *
 * Children: one or more. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothIntersection", "radius": 0.3, "children": [{"type": "sphere"}, {"type": "box"}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfSmoothIntersection, sdfSmoothIntersectionC).
 */
#ifndef vtkSDFSmoothIntersection_h
#define vtkSDFSmoothIntersection_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothIntersection : public vtkSDFNode
{
public:
  static vtkSDFSmoothIntersection* New();
  vtkTypeMacro(vtkSDFSmoothIntersection, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothIntersection"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 1; }
  int GetMaximumNumberOfChildren() override { return -1; }

  ///@{
  /** Typed access to the `radius` parameter. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFSmoothIntersection();
  ~vtkSDFSmoothIntersection() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;
  void ComputeDerivedValues(std::vector<float>& packed) override;

private:
  vtkSDFSmoothIntersection(const vtkSDFSmoothIntersection&) = delete;
  void operator=(const vtkSDFSmoothIntersection&) = delete;
};

#endif
