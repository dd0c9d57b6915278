/**
 * @class   vtkSDFUnion
 * @brief   Union (minimum) of one or more children (exact where the children are).
 *
 * Children: one or more.
 * JSON: `{"type": "union", "children": [{"type": "sphere"}, {"type": "box"}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfUnion, sdfUnionC).
 */
#ifndef vtkSDFUnion_h
#define vtkSDFUnion_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFUnion : public vtkSDFNode
{
public:
  static vtkSDFUnion* New();
  vtkTypeMacro(vtkSDFUnion, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "union"; }
  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 1; }
  int GetMaximumNumberOfChildren() override { return -1; }

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFUnion();
  ~vtkSDFUnion() override = default;
#ifndef __VTK_WRAP__
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
#endif
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFUnion(const vtkSDFUnion&) = delete;
  void operator=(const vtkSDFUnion&) = delete;
};

#endif
