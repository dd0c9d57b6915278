/**
 * @class   vtkSDFRoundedBox
 * @brief   A box with rounded edges: half sizes size grown by the rounding radius (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfRoundedBox() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *   - `radius` (float, non-negative, default 0.1)
 *
 * JSON: `{"type": "roundedBox", "size": [3, 20, 3], "radius": 0.5}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfRoundedBox.
 */
#ifndef vtkSDFRoundedBox_h
#define vtkSDFRoundedBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFRoundedBox : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFRoundedBox);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFVec3ParameterMacro(Size, "size");
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
