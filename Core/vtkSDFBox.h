/**
 * @class   vtkSDFBox
 * @brief   Axis-aligned box given by its centre and half sizes (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *
 * JSON: `{"type": "box", "center": [0, 0, 0], "size": [1, 2, 3]}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFBox_h
#define vtkSDFBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFBox : public vtkSDFNode
{
public:
  static vtkSDFBox* New();
  vtkTypeMacro(vtkSDFBox, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "box"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetSize(double x, double y, double z) { this->SetParameter("size", x, y, z); }
  void GetSize(double v[3]);
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFBox();
  ~vtkSDFBox() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFBox(const vtkSDFBox&) = delete;
  void operator=(const vtkSDFBox&) = delete;
};

#endif
