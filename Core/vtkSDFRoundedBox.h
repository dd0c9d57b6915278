/**
 * @class   vtkSDFRoundedBox
 * @brief   Box of half sizes `size` grown by a rounding radius (outer half sizes size + radius), as
 * the seed's distanceRoundedBox (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *   - `radius` (float, non negative, default 0.1)
 *
 * JSON: `{"type": "roundedBox", "size": [3, 20, 3], "radius": 0.5}`
 * The formula is written once in Shaders/sdf/sdfPrimitives.glsl and shared by the CPU
 * evaluation and the GPU tracer.
 */
#ifndef vtkSDFRoundedBox_h
#define vtkSDFRoundedBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFRoundedBox : public vtkSDFNode
{
public:
  static vtkSDFRoundedBox* New();
  vtkTypeMacro(vtkSDFRoundedBox, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "roundedBox"; }
  double GetLipschitz() override { return 1.0; }
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** Typed access to the parameters. */
  void SetCenter(double x, double y, double z) { this->SetParameter("center", x, y, z); }
  void GetCenter(double v[3]);
  void SetSize(double x, double y, double z) { this->SetParameter("size", x, y, z); }
  void GetSize(double v[3]);
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFRoundedBox();
  ~vtkSDFRoundedBox() override = default;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFRoundedBox(const vtkSDFRoundedBox&) = delete;
  void operator=(const vtkSDFRoundedBox&) = delete;
};

#endif
