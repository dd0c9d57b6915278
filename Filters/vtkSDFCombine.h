/**
 * @class   vtkSDFCombine
 * @brief   Combines the SDFs of its inputs with a CSG or smooth operator.
 *
 * Input: one or more data objects carrying an SDF in their field data (see
 * vtkSDFFieldData), e.g. outputs of vtkSDFSceneSource or vtkSDFPrimitiveSource, on the
 * repeatable port 0. Output: the box of the combined tree carrying its JSON ("SDF",
 * "SDFTime", "SDFBounds"), the same kind of data as the inputs, so combinations nest.
 *
 * Operations: UNION, INTERSECTION (any number of inputs); DIFFERENCE and
 * SMOOTH_DIFFERENCE subtract the union of the other inputs from the first; SMOOTH_UNION
 * and SMOOTH_INTERSECTION blend with Radius; BLEND (exactly two inputs) interpolates
 * their distances with Factor. Radius and Factor may also be time expressions
 * (RadiusExpression, FactorExpression, e.g. "0.5+0.25*sin(t)").
 *
 * Time: UPDATE_TIME_STEP of the request, else the first input's "SDFTime". An
 * unbounded result uses ProxyBounds or else the union of the inputs' "SDFBounds".
 * Inputs without an SDF and invalid values are errors with an empty output.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFCombine> combine;
 * combine->AddInputConnection(box->GetOutputPort());
 * combine->AddInputConnection(sphere->GetOutputPort());
 * combine->SetOperationToSmoothUnion();
 * combine->SetRadius(0.3);
 * @endcode
 * Tests: Testing/Filters/TestSDFSources.cxx
 */
#ifndef vtkSDFCombine_h
#define vtkSDFCombine_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // std::string
#include <vector> // std::vector

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFCombine : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFCombine* New();
  vtkTypeMacro(vtkSDFCombine, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Operations
  {
    UNION = 0,
    INTERSECTION = 1,
    DIFFERENCE = 2,
    SMOOTH_UNION = 3,
    SMOOTH_INTERSECTION = 4,
    SMOOTH_DIFFERENCE = 5,
    BLEND = 6
  };

  ///@{
  /** The operator (default UNION). */
  vtkSetClampMacro(Operation, int, UNION, BLEND);
  vtkGetMacro(Operation, int);
  void SetOperationToUnion() { this->SetOperation(UNION); }
  void SetOperationToIntersection() { this->SetOperation(INTERSECTION); }
  void SetOperationToDifference() { this->SetOperation(DIFFERENCE); }
  void SetOperationToSmoothUnion() { this->SetOperation(SMOOTH_UNION); }
  void SetOperationToSmoothIntersection() { this->SetOperation(SMOOTH_INTERSECTION); }
  void SetOperationToSmoothDifference() { this->SetOperation(SMOOTH_DIFFERENCE); }
  void SetOperationToBlend() { this->SetOperation(BLEND); }
  /** The JSON type of an operation ("union", "smoothUnion", ...). */
  static const char* GetOperationAsString(int operation);
  ///@}

  ///@{
  /** Smoothing radius of the smooth operators (default 0.5); an expression overrides it. */
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetStdStringFromCharMacro(RadiusExpression);
  vtkGetCharFromStdStringMacro(RadiusExpression);
  ///@}

  ///@{
  /** Blend factor in [0, 1] (default 0.5; 0: the first input); an expression overrides it. */
  vtkSetMacro(Factor, double);
  vtkGetMacro(Factor, double);
  vtkSetStdStringFromCharMacro(FactorExpression);
  vtkGetCharFromStdStringMacro(FactorExpression);
  ///@}

  ///@{
  /** Box output for an unbounded result, and a limit of a bounded one; empty by default. */
  vtkSetVector6Macro(ProxyBounds, double);
  vtkGetVector6Macro(ProxyBounds, double);
  ///@}

  /** Removes every input connection (ParaView's clean command). */
  void RemoveAllInputs() { this->SetInputConnection(0, nullptr); }

protected:
  vtkSDFCombine();
  ~vtkSDFCombine() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /** The combined tree of the children, or nullptr with `error` set. */
  vtkSDFNode* Combine(const std::vector<vtkSDFNode*>& children, std::string& error);

  int Operation = UNION;
  double Radius = 0.5;
  std::string RadiusExpression;
  double Factor = 0.5;
  std::string FactorExpression;
  double ProxyBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };

private:
  vtkSDFCombine(const vtkSDFCombine&) = delete;
  void operator=(const vtkSDFCombine&) = delete;
};

#endif
