/**
 * @class   vtkSDFBlend
 * @brief   Linear blend (1 - factor) * a + factor * b of two children (a bound), e.g. the
 * default scene's time-varying box/torus morph.
 *
 * Children: exactly two. Parameter `factor` (unit interval, default 0.5).
 * JSON: `{"type": "blend", "factor": "sin(t)*0.5+0.5", "children": [{"type": "roundedBox", "size":
 * [6, 3, 3], "radius": 0.5}, {"type": "torus", "majorRadius": 5, "minorRadius": 3}]}` The operator
 * is written once in Shaders/sdf/sdfOperators.glsl (sdfBlend, sdfBlendC).
 */
#ifndef vtkSDFBlend_h
#define vtkSDFBlend_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFBlend : public vtkSDFFoldNode
{
  vtkSDFFoldNodeMacro(vtkSDFBlend);

public:
  double GetLipschitz() override;

  ///@{
  /** Typed access to the `factor` parameter. */
  vtkSDFFloatParameterMacro(Factor, "factor");
  ///@}
};

#endif
