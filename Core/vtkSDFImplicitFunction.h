/**
 * @class   vtkSDFImplicitFunction
 * @brief   Makes any vtkImplicitFunction a distance bound: f / L with a Lipschitz
 *          constant L, given or estimated, over a user-given region.
 *
 * L must satisfy |f(x) - f(y)| <= L |x - y| inside the region [RegionMin, RegionMax], and
 * the surface must lie inside the region. The node evaluates f at the point clamped into
 * the region, divided by L, and takes the max with the distance to the region's box:
 * both terms are 1-Lipschitz everywhere, so the value is a true distance bound with
 * Lipschitz constant 1 and the same zero set.
 *
 * Choosing L: leave `lipschitz` unset (0, the default) and the node estimates it when it
 * updates, as LipschitzMargin() (1.25) times the steepest slope it samples on the
 * GpuResolution^3 grid over the region (the function's FunctionGradient and central
 * differences at every sample, and the differences between neighbouring samples;
 * GetMeasuredSlope()). A given
 * constant below that slope draws a warning: the tracer may step through the surface.
 * A larger L is safe but slow, since steps shrink as value / L: keep the region tight
 * around the surface, where the gradient of most implicit functions (quadrics,
 * superquadrics) is smallest.
 *
 * No children. Parameters: `lipschitz` (float, >= 0, default 0: estimate), `regionMin`,
 * `regionMax` (vec3). Input: SetFunction(vtkImplicitFunction*). The CPU evaluates the
 * function itself; the GPU cannot run arbitrary C++, so the tracer reads the same bound
 * sampled on a GpuResolution^3 grid over the region from a 3D texture (trilinear).
 * VTK's own functions convert exactly with vtkSDFFromImplicitFunction instead.
 */
#ifndef vtkSDFImplicitFunction_h
#define vtkSDFImplicitFunction_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class vtkFloatArray;
class vtkImageData;

class SDFTRACECORE_EXPORT vtkSDFImplicitFunction : public vtkSDFNode
{
public:
  static vtkSDFImplicitFunction* New();
  vtkTypeMacro(vtkSDFImplicitFunction, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "implicitFunction"; }
  /** The constant the function's value is divided by: `lipschitz`, or the estimate. */
  double GetLocalLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  vtkMTimeType GetMTime() override;

  ///@{
  /** The wrapped function. */
  virtual void SetFunction(vtkImplicitFunction* f);
  vtkGetObjectMacro(Function, vtkImplicitFunction);
  ///@}

  ///@{
  /** Typed access to the parameters. */
  void SetFunctionLipschitz(double v) { this->SetParameter("lipschitz", v); }
  void SetRegion(const double b[6]);
  ///@}

  /** The steepest slope of the function sampled at the last update (0 without one). */
  double GetMeasuredSlope()
  {
    this->Update();
    return this->MeasuredSlope;
  }
  /** What an estimated constant adds to the measured slope, for what lies between samples. */
  static double LipschitzMargin() { return 1.25; }

  ///@{
  /** Samples per axis of the grid the GPU reads (default 64, at least 2). */
  vtkSetClampMacro(GpuResolution, int, 2, 512);
  vtkGetMacro(GpuResolution, int);
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
#endif

protected:
  bool HasExternalData() const override
  {
    return true;
  }
  vtkSDFImplicitFunction();
  ~vtkSDFImplicitFunction() override;

  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

  void ComputeDerivedValues(std::vector<float>& packed) override;
  // A virtual call into VTK per point (a texture read on the GPU).
  int GetOwnEvaluationCost() override
  {
    return vtkSDFNode::GetCullingCost();
  }

  void SampleFunction(const glm::vec3& lo, const glm::vec3& hi, vtkFloatArray* values);
  double MeasureSlope(vtkFloatArray* values);
  double DifferenceGradient(const double x[3], double step);

  vtkImplicitFunction* Function = nullptr;
  double MeasuredSlope = 0.0;
  int GpuResolution = 64;
  vtkImageData* GpuGrid = nullptr;

private:
  vtkSDFImplicitFunction(const vtkSDFImplicitFunction&) = delete;
  void operator=(const vtkSDFImplicitFunction&) = delete;
};

#endif
