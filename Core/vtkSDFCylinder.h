/**
 * @class   vtkSDFCylinder
 * @brief   An infinite cylinder along Y through a centre (exact distance; unbounded).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfInfiniteCylinder() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *
 * JSON: `{"type": "cylinder", "center": [0, 0, 0], "radius": 1}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfInfiniteCylinder.
 */
#ifndef vtkSDFCylinder_h
#define vtkSDFCylinder_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCylinder : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFCylinder);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
