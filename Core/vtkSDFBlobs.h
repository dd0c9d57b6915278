/**
 * @class   vtkSDFBlobs
 * @brief   Field-generator blobs (metaballs):
 *          F(p) = 1 / (sum_i 1 / |p - s_i|^2) + T.
 *
 * F is an implicit function, not a distance. With g = 1 / sum(...) one
 * has |grad g| <= 2 min_i |p - s_i|, so over a bounded region F is Lipschitz with
 * L = 2 max r_min (GetLocalLipschitz()); the surface lies within sqrt(n |T|) of the
 * centres, and the node's value is max(F(clamped p) / L, distance to that region)
 * (sdfClampToRegion): a 1-Lipschitz distance bound with F's zero set.
 * Two centres moved close together melt into one blob.
 *
 * No children. Parameters: `threshold` T (float, must be negative; the surface of one
 * centre is the sphere of radius sqrt(-T)), and centres `center0`, `center1`, ...
 * (vec3 each, numbers or time expressions).
 * JSON: `{"type": "blobs", "threshold": -1, "centers": [[-1, 0, 0], ["0.8*sin(t)", 0, 0]]}`
 */
#ifndef vtkSDFBlobs_h
#define vtkSDFBlobs_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

class SDFTRACECORE_EXPORT vtkSDFBlobs : public vtkSDFNode
{
  vtkSDFNodeClassMacro(vtkSDFBlobs, vtkSDFNode);

public:
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "blobs"; }
  double GetLocalLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;

  ///@{
  /** The threshold T (negative). */
  vtkSDFFloatParameterMacro(Threshold, "threshold");
  ///@}

  ///@{
  /** Centres; AddCenter returns the new centre's index. */
  int AddCenter(double x, double y, double z);
  int GetNumberOfCenters();
  void SetCenter(int i, double x, double y, double z);
  void GetCenter(int i, double c[3]);
  ///@}

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override;
#endif

protected:
  void ComputeDerivedValues(std::vector<float>& packed) override;
  int GetOwnEvaluationCost() override
  {
    return this->NumberOfCenters > 1 ? this->NumberOfCenters : 1;
  }
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  int NumberOfCenters = 0;
};

#endif
