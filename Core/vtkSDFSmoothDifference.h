/**
 * @class   vtkSDFSmoothDifference
 * @brief   Smooth difference of two children with blend radius `radius` (a bound).
 *
 * Children: exactly two. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothDifference", "radius": 0.2, "children": [{"type": "box"}, {"type": "sphere", "radius": 1.2}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfSmoothDifference, sdfSmoothDifferenceC).
 */
#ifndef vtkSDFSmoothDifference_h
#define vtkSDFSmoothDifference_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothDifference : public vtkSDFNode
{
public:
  static vtkSDFSmoothDifference* New();
  vtkTypeMacro(vtkSDFSmoothDifference, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothDifference"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 2; }
  int GetMaximumNumberOfChildren() override { return 2; }

  ///@{
  /** Typed access to the `radius` parameter. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFSmoothDifference();
  ~vtkSDFSmoothDifference() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFSmoothDifference(const vtkSDFSmoothDifference&) = delete;
  void operator=(const vtkSDFSmoothDifference&) = delete;
};

#endif
