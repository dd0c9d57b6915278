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
  vtkSDFUnaryNodeMacro(vtkSDFAffine, "affine");
  vtkSDFUnaryPointMapMacro();
  vtkSDFUnaryDistanceMapMacro();
  void ComputeDerivedValues(std::vector<float>& packed) override;

public:
  double GetLocalLipschitz() override;

  /** Sets M and offset from the upper 3x4 block of a 4x4 matrix. */
  void SetMatrix(vtkMatrix4x4* m);
};

#endif
