/**
 * @class   vtkSDFTranslate
 * @brief   Moves its child by `offset` (isometry: exact).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `offset` (vec3, any, default 0, 0, 0)
 *
 * JSON: `{"type": "translate", "offset": [0, 5, 0], "child": {"type": "sphere", "radius": 3}}`
 */
#ifndef vtkSDFTranslate_h
#define vtkSDFTranslate_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFTranslate : public vtkSDFUnaryNode
{
public:
  static vtkSDFTranslate* New();
  vtkTypeMacro(vtkSDFTranslate, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "translate"; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetOffset(double x, double y, double z) { this->SetParameter("offset", x, y, z); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFTranslate)
#endif

protected:
  vtkSDFTranslate();
  ~vtkSDFTranslate() override = default;

#ifndef __VTK_WRAP__
  glm::vec3 MapPoint(const glm::vec3& p) const override;
  void MapPoints(const glm::vec3* p, glm::vec3* q, int n) const override;
#endif
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override;

private:
  vtkSDFTranslate(const vtkSDFTranslate&) = delete;
  void operator=(const vtkSDFTranslate&) = delete;
};

#endif
