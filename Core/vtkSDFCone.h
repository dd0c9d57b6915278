/**
 * @class   vtkSDFCone
 * @brief   A capped cone along Y about a centre: radius1 at the bottom (y = -halfHeight), radius2
 * at the top (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCappedCone() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `halfHeight` (float, positive, default 1)
 *   - `radius1` (float, non-negative, default 1)
 *   - `radius2` (float, non-negative, default 0)
 *
 * JSON: `{"type": "cone", "halfHeight": 1, "radius1": 1, "radius2": 0.2}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCappedCone.
 */
#ifndef vtkSDFCone_h
#define vtkSDFCone_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCone : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFCone);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(HalfHeight, "halfHeight");
  vtkSDFFloatParameterMacro(Radius1, "radius1");
  vtkSDFFloatParameterMacro(Radius2, "radius2");
  ///@}
};

#endif
