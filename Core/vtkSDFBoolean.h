/**
 * @class   vtkSDFBoolean
 * @brief   Union, intersection or difference of the children, one class with an operation
 *          enum like vtkImplicitBoolean.
 *
 * Operations, with their JSON types and shared operators (Shaders/sdf/sdfOperators.glsl):
 *   - UNION (`union`, sdfUnion: min, exact where the children are; one or more children)
 *   - INTERSECTION (`intersection`, sdfIntersection: max, a bound; one or more children)
 *   - DIFFERENCE (`difference`, sdfDifference: max(a, -b), a bound; exactly two children)
 *
 * JSON: `{"type": "union", "children": [{"type": "sphere"}, {"type": "box"}]}`
 * Example:
 * @code
 * vtkNew<vtkSDFBoolean> cut;
 * cut->SetOperationToDifference();
 * cut->AddChild(box);
 * cut->AddChild(sphere);
 * @endcode
 */
#ifndef vtkSDFBoolean_h
#define vtkSDFBoolean_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFFoldNode.h"

class SDFTRACECORE_EXPORT vtkSDFBoolean : public vtkSDFFoldNode
{
  vtkSDFFoldNodeMacro(vtkSDFBoolean);

public:
  enum Operations
  {
    UNION = 0,
    INTERSECTION = 1,
    DIFFERENCE = 2
  };

  ///@{
  /** The operation (default UNION). */
  void SetOperationToUnion() { this->SetOperation(UNION); }
  void SetOperationToIntersection() { this->SetOperation(INTERSECTION); }
  void SetOperationToDifference() { this->SetOperation(DIFFERENCE); }
  ///@}
};

#endif
