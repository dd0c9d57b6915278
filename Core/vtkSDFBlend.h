/**
 * @class   vtkSDFBlend
 * @brief   Linear blend (1 - factor) * a + factor * b of two children (a bound), e.g. the
 * default scene's time-varying box/torus morph.
 *
 * Children: exactly two. Parameter `factor` (unit interval, default 0.5).
 * JSON: `{"type": "blend", "factor": "sin(t)*0.5+0.5", "children": [{"type": "roundedBox", "size":
 * [6, 3, 3], "radius": 0.5}, {"type": "torus", "majorRadius": 5, "minorRadius": 3}]}` The operator
 * is written once in Shaders/sdf/sdfOperators.glsl (sdfBlend, sdfBlendC).
 */
#ifndef vtkSDFBlend_h
#define vtkSDFBlend_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFBlend : public vtkSDFFoldNode
{
public:
  static vtkSDFBlend* New();
  vtkTypeMacro(vtkSDFBlend, vtkSDFFoldNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  double GetLipschitz() override;

  ///@{
  /** Typed access to the `factor` parameter. */
  void SetFactor(double v) { this->SetParameter("factor", v); }
  double GetFactor() { return this->GetParameter("factor"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  vtkSDFBlend();
  ~vtkSDFBlend() override = default;

#ifndef __VTK_WRAP__
  const Operator* GetOperators(int& count) const override;
  void CombineBatch(float* a, const float* b, int n) const override;
  void CombineScattered(float* a, const float* b, const unsigned char* index, int m) const override;
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;
#endif

private:
  vtkSDFBlend(const vtkSDFBlend&) = delete;
  void operator=(const vtkSDFBlend&) = delete;
};

#endif
