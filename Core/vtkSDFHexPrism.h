/**
 * @class   vtkSDFHexPrism
 * @brief   A hexagonal prism along Y about a centre: radius from the axis to the middle of a side,
 * halfHeight along Y (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfHexPrism() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *   - `halfHeight` (float, positive, default 1)
 *
 * JSON: `{"type": "hexPrism", "center": [0, 1, 0], "radius": 0.5, "halfHeight": 1}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfHexPrism.
 */
#ifndef vtkSDFHexPrism_h
#define vtkSDFHexPrism_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFHexPrism : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFHexPrism);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(Radius, "radius");
  vtkSDFFloatParameterMacro(HalfHeight, "halfHeight");
  ///@}
};

#endif
