/**
 * @class   vtkSDFOnion
 * @brief   Turns its child into a shell of half thickness `thickness` (|d| - th).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `thickness` (float, positive, default 0.1)
 *
 * JSON: `{"type": "onion", "thickness": 0.1, "child": {"type": "sphere"}}`
 */
#ifndef vtkSDFOnion_h
#define vtkSDFOnion_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFOnion : public vtkSDFUnaryNode
{
public:
  static vtkSDFOnion* New();
  vtkTypeMacro(vtkSDFOnion, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "onion"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetThickness(double v) { this->SetParameter("thickness", v); }
  double GetThickness() { return this->GetParameter("thickness"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFOnion)
#endif

protected:
  vtkSDFOnion();
  ~vtkSDFOnion() override = default;

#ifndef __VTK_WRAP__
  float MapDistance(float d, const glm::vec3& p) const override;
  void MapDistances(float* d, const glm::vec3* p, int n) const override;
#endif
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override;

private:
  vtkSDFOnion(const vtkSDFOnion&) = delete;
  void operator=(const vtkSDFOnion&) = delete;
};

#endif
