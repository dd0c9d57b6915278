/**
 * @class   vtkSDFPrimitiveSource
 * @brief   Source of one SDF primitive (sphere, box, torus, ...) as pipeline data.
 *
 * Input: none. NodeType names the primitive by its JSON type ("sphere", "box",
 * "roundedBox", "torus", "capsule", "cappedCylinder", "cylinder", "cone", "plane",
 * "ellipsoid"); the properties below are named after the JSON parameters and each is
 * used by the primitives that have a parameter of that name (e.g. Radius is a
 * sphere's radius and a rounded box's rounding). ParaView shows one source per
 * primitive ("SDF Sphere", ...), each a proxy of this class with its own defaults.
 *
 * Output: the primitive's box carrying "SDF", "SDFTime" and "SDFBounds" (see
 * vtkSDFFieldData), as vtkSDFSceneSource's. Unbounded primitives (plane, infinite
 * cylinder) need ProxyBounds. Invalid values (a negative radius) are errors with an
 * empty output.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFPrimitiveSource> torus;
 * torus->SetNodeType("torus");
 * torus->SetMajorRadius(2.0);
 * torus->SetMinorRadius(0.5);
 * @endcode
 * Tests: Testing/Filters/TestSDFSources.cxx
 */
#ifndef vtkSDFPrimitiveSource_h
#define vtkSDFPrimitiveSource_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <array>  // std::array
#include <map>    // std::map
#include <string> // std::string

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFPrimitiveSource : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFPrimitiveSource* New();
  vtkTypeMacro(vtkSDFPrimitiveSource, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** JSON type of the primitive (default "sphere"). */
  vtkSetStdStringFromCharMacro(NodeType);
  vtkGetCharFromStdStringMacro(NodeType);
  ///@}

  ///@{
  /** Parameters, named after the JSON ones; each applies where the primitive has it. */
  vtkSetVector3Macro(Center, double);
  vtkGetVector3Macro(Center, double);
  vtkSetMacro(Radius, double);
  vtkGetMacro(Radius, double);
  vtkSetVector3Macro(Size, double);
  vtkGetVector3Macro(Size, double);
  vtkSetMacro(MajorRadius, double);
  vtkGetMacro(MajorRadius, double);
  vtkSetMacro(MinorRadius, double);
  vtkGetMacro(MinorRadius, double);
  vtkSetMacro(HalfHeight, double);
  vtkGetMacro(HalfHeight, double);
  vtkSetMacro(Radius1, double);
  vtkGetMacro(Radius1, double);
  vtkSetMacro(Radius2, double);
  vtkGetMacro(Radius2, double);
  vtkSetVector3Macro(PointA, double);
  vtkGetVector3Macro(PointA, double);
  vtkSetVector3Macro(PointB, double);
  vtkGetVector3Macro(PointB, double);
  vtkSetVector3Macro(Radii, double);
  vtkGetVector3Macro(Radii, double);
  vtkSetVector3Macro(Normal, double);
  vtkGetVector3Macro(Normal, double);
  vtkSetMacro(Offset, double);
  vtkGetMacro(Offset, double);
  ///@}

  ///@{
  /**
   * Any parameter of the primitive by its JSON name, one or three components (what the
   * generated ParaView proxies call, so a new primitive needs no setter here). A value
   * set this way takes precedence over the named properties above.
   */
  void SetParameter(const char* name, double v);
  void SetParameter(const char* name, double x, double y, double z);
  /** Forgets the values set with SetParameter(). */
  void ClearParameters();
  ///@}

  ///@{
  /** Node colour for per-node colouring, used when UseColor is on (default off). */
  vtkSetVector3Macro(Color, double);
  vtkGetVector3Macro(Color, double);
  vtkSetMacro(UseColor, bool);
  vtkGetMacro(UseColor, bool);
  vtkBooleanMacro(UseColor, bool);
  ///@}

  ///@{
  /** Box output for an unbounded primitive, and a limit of a bounded one; empty by default. */
  vtkSetVector6Macro(ProxyBounds, double);
  vtkGetVector6Macro(ProxyBounds, double);
  ///@}

  /**
   * A new node of NodeType with the parameters set (the caller owns it), or nullptr and
   * `error` filled on an unknown type or a bad value.
   */
  VTK_NEWINSTANCE vtkSDFNode* CreateNode(std::string& error);

protected:
  vtkSDFPrimitiveSource();
  ~vtkSDFPrimitiveSource() override = default;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  std::string NodeType = "sphere";
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 1.0;
  double Size[3] = { 1.0, 1.0, 1.0 };
  double MajorRadius = 1.0;
  double MinorRadius = 0.25;
  double HalfHeight = 1.0;
  double Radius1 = 1.0;
  double Radius2 = 0.0;
  double PointA[3] = { 0.0, -1.0, 0.0 };
  double PointB[3] = { 0.0, 1.0, 0.0 };
  double Radii[3] = { 1.0, 0.5, 0.25 };
  double Normal[3] = { 0.0, 1.0, 0.0 };
  double Offset = 0.0;
  double Color[3] = { 0.8, 0.8, 0.8 };
  bool UseColor = false;
  double ProxyBounds[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  // Values given by SetParameter(): the components and how many there are.
  std::map<std::string, std::pair<std::array<double, 3>, int>> Parameters;

private:
  void StoreParameter(const char* name, const std::array<double, 3>& v, int size);

  vtkSDFPrimitiveSource(const vtkSDFPrimitiveSource&) = delete;
  void operator=(const vtkSDFPrimitiveSource&) = delete;
};

#endif
