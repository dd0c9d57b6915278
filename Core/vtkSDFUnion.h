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
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFUnion : public vtkSDFFoldNode
{
public:
  static vtkSDFUnion* New();
  vtkTypeMacro(vtkSDFUnion, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "union"; }

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFUnion)
#endif

protected:
  vtkSDFUnion();
  ~vtkSDFUnion() override = default;

  int GetBoundsRule() const override { return UNION_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfUnion"; }
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFUnion(const vtkSDFUnion&) = delete;
  void operator=(const vtkSDFUnion&) = delete;
};

#endif
