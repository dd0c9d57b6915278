/**
 * @class   vtkSDFSmoothBoolean
 * @brief   Smooth union, intersection or difference of the children with blend radius
 *          `radius` (a bound), one class with an operation enum.
 *
 * Operations, with their JSON types and shared operators (Shaders/sdf/sdfOperators.glsl):
 *   - SMOOTH_UNION (`smoothUnion`, sdfSmoothUnion: polynomial smooth minimum; one or more
 *     children; the surface may bulge by radius / 4 per fold beyond the children's boxes)
 *   - SMOOTH_INTERSECTION (`smoothIntersection`, sdfSmoothIntersection; one or more)
 *   - SMOOTH_DIFFERENCE (`smoothDifference`, sdfSmoothDifference; exactly two children)
 *
 * Parameter `radius` (positive, default 0.5). Each operator's gradient is a convex
 * combination of the children's, so the Lipschitz constant is the largest of theirs.
 * JSON: `{"type": "smoothUnion", "radius": 0.5, "children": [{"type": "sphere"}, {"type":
 * "box", "center": [1, 0, 0]}]}`
 */
#ifndef vtkSDFSmoothBoolean_h
#define vtkSDFSmoothBoolean_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFSmoothBoolean : public vtkSDFFoldNode
{
  vtkSDFFoldNodeMacro(vtkSDFSmoothBoolean);
  double GetBoundsPadding() override;

public:
  enum Operations
  {
    SMOOTH_UNION = 0,
    SMOOTH_INTERSECTION = 1,
    SMOOTH_DIFFERENCE = 2
  };

  ///@{
  /** The operation (default SMOOTH_UNION). */
  void SetOperationToUnion() { this->SetOperation(SMOOTH_UNION); }
  void SetOperationToIntersection() { this->SetOperation(SMOOTH_INTERSECTION); }
  void SetOperationToDifference() { this->SetOperation(SMOOTH_DIFFERENCE); }
  ///@}

  ///@{
  /** Typed access to the `radius` parameter. */
  vtkSDFFloatParameterMacro(Radius, "radius");
  ///@}
};

#endif
