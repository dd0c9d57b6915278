/**
 * @class   vtkSDFBox
 * @brief   An axis-aligned box about a centre; size holds its half sizes (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfBox() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `center` (vec3, any, default 0, 0, 0)
 *   - `size` (vec3, positive, default 1, 1, 1)
 *
 * JSON: `{"type": "box", "center": [0, 0, 0], "size": [1, 2, 3]}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfBox.
 */
#ifndef vtkSDFBox_h
#define vtkSDFBox_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFBox : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFBox);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Center, "center");
  vtkSDFVec3ParameterMacro(Size, "size");
  ///@}
};

#endif
