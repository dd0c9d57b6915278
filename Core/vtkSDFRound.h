/**
 * @class   vtkSDFRound
 * @brief   Rounds its child: the surface grown outward by `radius` (d - r; exact where the child
 * is).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `radius` (float, non negative, default 0.1)
 *
 * JSON: `{"type": "round", "radius": 0.2, "child": {"type": "box"}}`
 */
#ifndef vtkSDFRound_h
#define vtkSDFRound_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFRound : public vtkSDFUnaryNode
{
public:
  static vtkSDFRound* New();
  vtkTypeMacro(vtkSDFRound, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "round"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFRound)
#endif

protected:
  vtkSDFRound();
  ~vtkSDFRound() override = default;

#ifndef __VTK_WRAP__
  float MapDistance(float d, const glm::vec3& p) const override;
  void MapDistances(float* d, const glm::vec3* p, int n) const override;
#endif
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override;

private:
  vtkSDFRound(const vtkSDFRound&) = delete;
  void operator=(const vtkSDFRound&) = delete;
};

#endif
