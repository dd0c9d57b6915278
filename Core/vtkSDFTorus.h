/**
 * @class   vtkSDFTorus
 * @brief   A torus about the Y axis: majorRadius from the centre to the tube centre, minorRadius of
 * the tube (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfTorus() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `majorRadius` (float, positive, default 1)
 *   - `minorRadius` (float, positive, default 0.25)
 *
 * JSON: `{"type": "torus", "majorRadius": 5, "minorRadius": 3}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfTorus.
 */
#ifndef vtkSDFTorus_h
#define vtkSDFTorus_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFTorus : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFTorus);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFFloatParameterMacro(MajorRadius, "majorRadius");
  vtkSDFFloatParameterMacro(MinorRadius, "minorRadius");
  ///@}
};

#endif
