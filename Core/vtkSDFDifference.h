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
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFDifference : public vtkSDFFoldNode
{
public:
  static vtkSDFDifference* New();
  vtkTypeMacro(vtkSDFDifference, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "difference"; }
  int GetMinimumNumberOfChildren() override { return 2; }
  int GetMaximumNumberOfChildren() override { return 2; }

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFDifference)
#endif

protected:
  vtkSDFDifference();
  ~vtkSDFDifference() override = default;

  int GetBoundsRule() const override { return FIRST_CHILD_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfDifference"; }
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFDifference(const vtkSDFDifference&) = delete;
  void operator=(const vtkSDFDifference&) = delete;
};

#endif
