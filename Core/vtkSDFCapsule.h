/**
 * @class   vtkSDFCapsule
 * @brief   A capsule: the points within radius of the segment pointA-pointB (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCapsule() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `pointA` (vec3, any, default 0, -1, 0)
 *   - `pointB` (vec3, any, default 0, 1, 0)
 *   - `radius` (float, positive, default 0.5)
 *
 * JSON: `{"type": "capsule", "pointA": [0, -1, 0], "pointB": [0, 1, 0], "radius": 0.5}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCapsule.
 */
#ifndef vtkSDFCapsule_h
#define vtkSDFCapsule_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCapsule : public vtkSDFPrimitive
{
public:
  static vtkSDFCapsule* New();
  vtkTypeMacro(vtkSDFCapsule, vtkSDFPrimitive);

  ///@{
  /** Typed access to the parameters. */
  void SetPointA(double x, double y, double z) { this->SetParameter("pointA", x, y, z); }
  void GetPointA(double v[3]) { this->GetParameterVector("pointA", v); }
  void SetPointB(double x, double y, double z) { this->SetParameter("pointB", x, y, z); }
  void GetPointB(double v[3]) { this->GetParameterVector("pointB", v); }
  void SetRadius(double v) { this->SetParameter("radius", v); }
  double GetRadius() { return this->GetParameter("radius"); }
  ///@}

#ifndef __VTK_WRAP__
  vtkSDFPrimitiveEvaluateMacro();
#endif

protected:
  vtkSDFCapsule();
  ~vtkSDFCapsule() override = default;
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override;

private:
  vtkSDFCapsule(const vtkSDFCapsule&) = delete;
  void operator=(const vtkSDFCapsule&) = delete;
};

#endif
