/**
 * @class   vtkSDFCapsule
 * @brief   A capsule: the points within radius of the segment pointA-pointB (exact distance).
 *
 * Parameters (numbers or time expressions, see vtkSDFNode), in the call order of
 * sdfCapsule() of Shaders/sdf/sdfPrimitives.glsl:
 *   - `pointA` (vec3, any, default 0, -1, 0)
 *   - `pointB` (vec3, any, default 0, 1, 0)
 *   - `radius` (float, positive, default 0.5)
 *
 * JSON: `{"type": "capsule", "pointA": [0, -1, 0], "pointB": [0, 1, 0], "radius": 0.5}`
 * The class is declared once (vtkSDFPrimitive): the CPU evaluation, the GPU tracer,
 * the JSON keys and the ParaView source all call or follow sdfCapsule.
 */
#ifndef vtkSDFCapsule_h
#define vtkSDFCapsule_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFPrimitive.h"

class SDFTRACECORE_EXPORT vtkSDFCapsule : public vtkSDFPrimitive
{
  vtkSDFPrimitiveMacro(vtkSDFCapsule);

public:
  ///@{
  /** Typed access to the parameters. */
  vtkSDFVec3ParameterMacro(PointA, "pointA");
  vtkSDFVec3ParameterMacro(PointB, "pointB");
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
