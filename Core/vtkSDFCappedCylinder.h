/**
 * @class   vtkSDFCappedCylinder
 * @brief   A cylinder along Y about a centre, of a radius and a half height (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCappedCylinder() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *   - `halfHeight` (float, positive, default 1)
 *
 * JSON: `{"type": "cappedCylinder", "radius": 1, "halfHeight": 2}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCappedCylinder.
 */
#ifndef vtkSDFCappedCylinder_h
#define vtkSDFCappedCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCappedCylinder : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFCappedCylinder);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(Radius, "radius");
  vtkSDFFloatParameterMacro(HalfHeight, "halfHeight");
  ///@}
};

#endif
