/**
 * @class   vtkSDFTranslate
 * @brief   Moves its child by `offset` (isometry: exact).
 *
 * One child. Parameters (numbers or time expressions, see vtkSDFNode):
 *   - `offset` (vec3, any, default 0, 0, 0)
 *
 * JSON: `{"type": "translate", "offset": [0, 5, 0], "child": {"type": "sphere", "radius": 3}}`
 */
#ifndef vtkSDFTranslate_h
#define vtkSDFTranslate_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFUnaryNode.h"

class SDFTRACECORE_EXPORT vtkSDFTranslate : public vtkSDFUnaryNode
{
  vtkSDFUnaryNodeMacro(vtkSDFTranslate, "translate");
  vtkSDFUnaryPointMapMacro();

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(Offset, "offset");
  ///@}
};

#endif
