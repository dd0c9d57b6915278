/**
 * @class   vtkSDFSmoothIntersection
 * @brief   Smooth intersection of one or more children with blend radius `radius` (a bound).
 *
 * Children: one or more. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothIntersection", "radius": 0.3, "children": [{"type": "sphere"}, {"type":
 * "box"}]}` The operator is written once in Shaders/sdf/sdfOperators.glsl (sdfSmoothIntersection,
 * sdfSmoothIntersectionC).
 */
#ifndef vtkSDFSmoothIntersection_h
#define vtkSDFSmoothIntersection_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothIntersection : public vtkSDFFoldNode
{
public:
  static vtkSDFSmoothIntersection* New();
  vtkTypeMacro(vtkSDFSmoothIntersection, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothIntersection"; }

  ///@{
  /** Typed access to the `radius` parameter. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFSmoothIntersection)
#endif

protected:
  vtkSDFSmoothIntersection();
  ~vtkSDFSmoothIntersection() override = default;

  int GetBoundsRule() const override { return INTERSECTION_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfSmoothIntersection"; }
  bool HasOperatorParameter() const override { return true; }
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFSmoothIntersection(const vtkSDFSmoothIntersection&) = delete;
  void operator=(const vtkSDFSmoothIntersection&) = delete;
};

#endif
