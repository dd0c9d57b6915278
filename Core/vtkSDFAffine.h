/**
 * @class   vtkSDFAffine
 * @brief   Maps the domain of its child by an affine map q = M p + offset.
 *
 * This is how a vtkImplicitFunction's Transform (which maps world points into the
 * function's frame) carries over to an SDF. A rigid M keeps the distance exact; any other
 * M scales distances by at most its largest singular value |M| (GetLocalLipschitz()), so
 * the value is max(child(M p + offset) / |M|, distance to the box), a 1-Lipschitz
 * distance bound that is at least the distance to the box outside it.
 *
 * One child. Parameters: `row0`, `row1`, `row2` (vec3, the rows of M, default identity),
 * `offset` (vec3). JSON: `{"type": "affine", "row0": [1, 0, 0], "row1": [0, 2, 0],
 * "row2": [0, 0, 1], "offset": [0, 0, 0], "child": {"type": "sphere"}}`
 */
#ifndef vtkSDFAffine_h
#define vtkSDFAffine_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class vtkMatrix4x4;

class SDFTRACECORE_EXPORT vtkSDFAffine : public vtkSDFUnaryNode
{
public:
  static vtkSDFAffine* New();
  vtkTypeMacro(vtkSDFAffine, vtkSDFUnaryNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override { return "affine"; }
  bool ComputeBounds(double bounds[6]) override;
  double GetLocalLipschitz() override;

  /** Sets M and offset from the upper 3x4 block of a 4x4 matrix. */
  void SetMatrix(vtkMatrix4x4* m);

#ifndef __VTK_WRAP__
  vtkSDFUnaryEvaluateMacro(vtkSDFAffine)
#endif

    protected : vtkSDFAffine();
  ~vtkSDFAffine() override = default;

#ifndef __VTK_WRAP__
  glm::vec3 MapPoint(const glm::vec3& p) const override;
  void MapPoints(const glm::vec3* p, glm::vec3* q, int n) const override;
  float MapDistance(float d, const glm::vec3& p) const override;
  void MapDistances(float* d, const glm::vec3* p, int n) const override;
#endif
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override;
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override;
  void ComputeDerivedValues(std::vector<float>& packed) override;

private:
  vtkSDFAffine(const vtkSDFAffine&) = delete;
  void operator=(const vtkSDFAffine&) = delete;
};

#endif
