/**
 * @class   vtkSDFSphere
 * @brief   A sphere of a given radius about a centre (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfSphere() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radius` (float, positive, default 1)
 *
 * JSON: `{"type": "sphere", "center": [0, 5, 0], "radius": 3}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfSphere.
 */
#ifndef vtkSDFSphere_h
#define vtkSDFSphere_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFSphere : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFSphere);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
