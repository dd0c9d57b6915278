/**
 * @class   vtkSDFEllipsoid
 * @brief   An axis-aligned ellipsoid about a centre with semi-axes radii (a bound, Lipschitz 1).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfEllipsoid() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `radii` (vec3, positive, default 1, 0.5, 0.25)
 *
 * JSON: `{"type": "ellipsoid", "radii": [2, 1, 0.5]}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfEllipsoid.
 */
#ifndef vtkSDFEllipsoid_h
#define vtkSDFEllipsoid_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFEllipsoid : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFEllipsoid);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFVec3ParameterMacro(Radii, "radii");
  ///@}
};

#endif
