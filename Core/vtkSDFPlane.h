/**
 * @class   vtkSDFPlane
 * @brief   The half space below the plane dot(p, n) = offset, n the normalized normal (exact
 * distance; unbounded).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfPlane() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `normal` (vec3, a non-zero direction, normalized, default 0, 1, 0)
 *   - `offset` (float, any, default 0)
 *
 * JSON: `{"type": "plane", "normal": [0, 1, 0], "offset": 0}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfPlane.
 */
#ifndef vtkSDFPlane_h
#define vtkSDFPlane_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFPlane : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFPlane);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Normal, "normal");
  vtkSDFFloatParameterMacro(Offset, "offset");
  ///@}
};

#endif
