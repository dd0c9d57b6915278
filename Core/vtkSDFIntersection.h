/**
 * @class   vtkSDFIntersection
 * @brief   Intersection (maximum) of one or more children (a bound: exact outside only where one
 * child dominates).
 *
 * Children: one or more.
 * JSON: `{"type": "intersection", "children": [{"type": "sphere"}, {"type": "box"}]}`
 * The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfIntersection,
 * sdfIntersectionC).
 */
#ifndef vtkSDFIntersection_h
#define vtkSDFIntersection_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFIntersection : public vtkSDFFoldNode
{
public:
  static vtkSDFIntersection* New();
  vtkTypeMacro(vtkSDFIntersection, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "intersection"; }

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFIntersection)
#endif

protected:
  vtkSDFIntersection();
  ~vtkSDFIntersection() override = default;

  int GetBoundsRule() const override { return INTERSECTION_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfIntersection"; }
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFIntersection(const vtkSDFIntersection&) = delete;
  void operator=(const vtkSDFIntersection&) = delete;
};

#endif
