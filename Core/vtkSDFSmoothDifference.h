/**
 * @class   vtkSDFSmoothDifference
 * @brief   Smooth difference of two children with blend radius `radius` (a bound).
 *
 * Children: exactly two. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothDifference", "radius": 0.2, "children": [{"type": "box"}, {"type":
 * "sphere", "radius": 1.2}]}` The operator is written once in Shaders/sdf/sdfOperators.glsl
 * (sdfSmoothDifference, sdfSmoothDifferenceC).
 */
#ifndef vtkSDFSmoothDifference_h
#define vtkSDFSmoothDifference_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothDifference : public vtkSDFFoldNode
{
public:
  static vtkSDFSmoothDifference* New();
  vtkTypeMacro(vtkSDFSmoothDifference, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothDifference"; }
  int GetMinimumNumberOfChildren() override { return 2; }
  int GetMaximumNumberOfChildren() override { return 2; }

  ///@{
  /** Typed access to the `radius` parameter. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFSmoothDifference)
#endif

protected:
  vtkSDFSmoothDifference();
  ~vtkSDFSmoothDifference() override = default;

  int GetBoundsRule() const override { return FIRST_CHILD_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfSmoothDifference"; }
  bool HasOperatorParameter() const override { return true; }
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFSmoothDifference(const vtkSDFSmoothDifference&) = delete;
  void operator=(const vtkSDFSmoothDifference&) = delete;
};

#endif
