/**
 * @class   vtkSDFIntersection
 * @brief   Intersection (maximum) of one or more children (a bound: exact outside only where one child dominates).
 *
 * Children: one or more.
 * JSON: `{"type": "intersection", "children": [{"type": "sphere"}, {"type": "box"}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfIntersection, sdfIntersectionC).
 */
#ifndef vtkSDFIntersection_h
#define vtkSDFIntersection_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFIntersection : public vtkSDFNode
{
public:
  static vtkSDFIntersection* New();
  vtkTypeMacro(vtkSDFIntersection, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "intersection"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 1; }
  int GetMaximumNumberOfChildren() override { return -1; }

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFIntersection();
  ~vtkSDFIntersection() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;
  void ComputeDerivedValues(std::vector<float>& packed) override;

private:
  vtkSDFIntersection(const vtkSDFIntersection&) = delete;
  void operator=(const vtkSDFIntersection&) = delete;
};

#endif
