/**
 * @class   vtkSDFTransformFilter
 * @brief   Wraps its input's SDF in a transform, deformation or distance map node.
 *
 * Input: a data object carrying an SDF in its field data (see vtkSDFFieldData).
 * Output: the box of the new tree carrying its JSON ("SDF", "SDFTime", "SDFBounds").
 *
 * Operations and the properties they use:
 * - TRANSLATE: Translation;
 * - ROTATE: RotationAxis, RotationAngle (degrees);
 * - SCALE: ScaleFactor (uniform, exact);
 * - NON_UNIFORM_SCALE: ScaleFactors (a distance bound);
 * - TWIST: TwistAxis, TwistRate (radians per unit length; a bound);
 * - BEND: BendRate (radians per unit length, in the XY plane; a bound);
 * - ROUND: RoundRadius (grows the surface by the radius, rounding its edges);
 * - ONION: OnionThickness (a shell of that thickness).
 * Expression, when not empty, replaces the operation's scalar (the angle, factor, rate,
 * radius or thickness) by a time expression, e.g. "45*t" for ROTATE.
 *
 * Time: UPDATE_TIME_STEP of the request, else the input's "SDFTime". An unbounded
 * result uses ProxyBounds or else the input's "SDFBounds". Errors (no SDF on the
 * input, a rejected value) leave the output empty.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFTransformFilter> twist;
 * twist->SetInputConnection(box->GetOutputPort());
 * twist->SetOperationToTwist();
 * twist->SetExpression("sin(4*t)/10");
 * @endcode
 * Tests: Testing/Filters/TestSDFSources.cxx
 */
#ifndef vtkSDFTransformFilter_h
#define vtkSDFTransformFilter_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // std::string

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFTransformFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFTransformFilter* New();
  vtkTypeMacro(vtkSDFTransformFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Operations
  {
    TRANSLATE = 0,
    ROTATE = 1,
    SCALE = 2,
    NON_UNIFORM_SCALE = 3,
    TWIST = 4,
    BEND = 5,
    ROUND = 6,
    ONION = 7
  };

  ///@{
  /** The node added above the input's tree (default TRANSLATE). */
  vtkSetClampMacro(Operation, int, TRANSLATE, ONION);
  vtkGetMacro(Operation, int);
  void SetOperationToTranslate() { this->SetOperation(TRANSLATE); }
  void SetOperationToRotate() { this->SetOperation(ROTATE); }
  void SetOperationToScale() { this->SetOperation(SCALE); }
  void SetOperationToNonUniformScale() { this->SetOperation(NON_UNIFORM_SCALE); }
  void SetOperationToTwist() { this->SetOperation(TWIST); }
  void SetOperationToBend() { this->SetOperation(BEND); }
  void SetOperationToRound() { this->SetOperation(ROUND); }
  void SetOperationToOnion() { this->SetOperation(ONION); }
  /** The JSON type of an operation ("translate", "twist", ...). */
  static const char* GetOperationAsString(int operation);
  ///@}

  ///@{
  /** Parameters of the operations (see the class description). */
  vtkSetVector3Macro(Translation, double);
  vtkGetVector3Macro(Translation, double);
  vtkSetVector3Macro(RotationAxis, double);
  vtkGetVector3Macro(RotationAxis, double);
  vtkSetMacro(RotationAngle, double);
  vtkGetMacro(RotationAngle, double);
  vtkSetMacro(ScaleFactor, double);
  vtkGetMacro(ScaleFactor, double);
  vtkSetVector3Macro(ScaleFactors, double);
  vtkGetVector3Macro(ScaleFactors, double);
  vtkSetVector3Macro(TwistAxis, double);
  vtkGetVector3Macro(TwistAxis, double);
  vtkSetMacro(TwistRate, double);
  vtkGetMacro(TwistRate, double);
  vtkSetMacro(BendRate, double);
  vtkGetMacro(BendRate, double);
  vtkSetMacro(RoundRadius, double);
  vtkGetMacro(RoundRadius, double);
  vtkSetMacro(OnionThickness, double);
  vtkGetMacro(OnionThickness, double);
  ///@}

  ///@{
  /** Time expression replacing the operation's scalar parameter; empty by default. */
  vtkSetStdStringFromCharMacro(Expression);
  vtkGetCharFromStdStringMacro(Expression);
  ///@}

  ///@{
  /** Box output for an unbounded result, and a limit of a bounded one; empty by default. */
  vtkSetVector6Macro(ProxyBounds, double);
  vtkGetVector6Macro(ProxyBounds, double);
  ///@}

protected:
  vtkSDFTransformFilter() = default;
  ~vtkSDFTransformFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  /** The new node above child, or nullptr with `error` set. */
  vtkSDFNode* Wrap(vtkSDFNode* child, std::string& error);

  int Operation = TRANSLATE;
  double Translation[3] = { 0.0, 0.0, 0.0 };
  double RotationAxis[3] = { 0.0, 1.0, 0.0 };
  double RotationAngle = 0.0;
  double ScaleFactor = 1.0;
  double ScaleFactors[3] = { 1.0, 1.0, 1.0 };
  double TwistAxis[3] = { 0.0, 1.0, 0.0 };
  double TwistRate = 0.0;
  double BendRate = 0.0;
  double RoundRadius = 0.1;
  double OnionThickness = 0.1;
  std::string Expression;
  double ProxyBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };

private:
  vtkSDFTransformFilter(const vtkSDFTransformFilter&) = delete;
  void operator=(const vtkSDFTransformFilter&) = delete;
};

#endif
