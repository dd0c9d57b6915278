/**
 * @class   vtkSDFSmoothUnion
 * @brief   Smooth union of one or more children: polynomial smooth minimum with blend radius `radius` (a bound).
 *
 * Children: one or more. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothUnion", "radius": 0.5, "children": [{"type": "sphere"}, {"type": "box", "center": [1, 0, 0]}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfSmoothUnion, sdfSmoothUnionC).
 */
#ifndef vtkSDFSmoothUnion_h
#define vtkSDFSmoothUnion_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothUnion : public vtkSDFNode
{
public:
  static vtkSDFSmoothUnion* New();
  vtkTypeMacro(vtkSDFSmoothUnion, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothUnion"; }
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
  vtkSDFSmoothUnion();
  ~vtkSDFSmoothUnion() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFSmoothUnion(const vtkSDFSmoothUnion&) = delete;
  void operator=(const vtkSDFSmoothUnion&) = delete;
};

#endif
