/**
 * @class   vtkSDFSmoothUnion
 * @brief   Smooth union of one or more children: polynomial smooth minimum with blend radius
 * `radius` (a bound).
 *
 * Children: one or more. Parameter `radius` (positive, default 0.5).
 * JSON: `{"type": "smoothUnion", "radius": 0.5, "children": [{"type": "sphere"}, {"type": "box",
 * "center": [1, 0, 0]}]}` The operator is written once in Shaders/sdf/sdfOperators.glsl
 * (sdfSmoothUnion, sdfSmoothUnionC).
 */
#ifndef vtkSDFSmoothUnion_h
#define vtkSDFSmoothUnion_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothUnion : public vtkSDFFoldNode
{
public:
  static vtkSDFSmoothUnion* New();
  vtkTypeMacro(vtkSDFSmoothUnion, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "smoothUnion"; }

  ///@{
  /** Typed access to the `radius` parameter. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFFoldEvaluateMacro(vtkSDFSmoothUnion)
#endif

protected:
  vtkSDFSmoothUnion();
  ~vtkSDFSmoothUnion() override = default;

  int GetBoundsRule() const override { return UNION_BOUNDS; }
  const char* GetOperatorName() const override { return "sdfSmoothUnion"; }
  bool HasOperatorParameter() const override { return true; }
  double GetBoundsPadding() override;
#ifndef __VTK_WRAP__
  float Combine(float a, float b) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFSmoothUnion(const vtkSDFSmoothUnion&) = delete;
  void operator=(const vtkSDFSmoothUnion&) = delete;
};

#endif
