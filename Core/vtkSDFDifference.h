/**
 * @class   vtkSDFDifference
 * @brief   First child minus the second: max(a, -b) (a bound).
 *
 * Children: exactly two.
 * JSON: `{"type": "difference", "children": [{"type": "box"}, {"type": "sphere", "radius": 1.2}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfDifference, sdfDifferenceC).
 */
#ifndef vtkSDFDifference_h
#define vtkSDFDifference_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFDifference : public vtkSDFNode
{
public:
  static vtkSDFDifference* New();
  vtkTypeMacro(vtkSDFDifference, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "difference"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 2; }
  int GetMaximumNumberOfChildren() override { return 2; }

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFDifference();
  ~vtkSDFDifference() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFDifference(const vtkSDFDifference&) = delete;
  void operator=(const vtkSDFDifference&) = delete;
};

#endif
