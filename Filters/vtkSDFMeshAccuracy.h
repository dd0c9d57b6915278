/**
 * @class   vtkSDFMeshAccuracy
 * @brief   Measures how well a surface mesh matches an SDF's iso-surface.
 *
 * Input: port 0, a vtkPolyData surface (e.g. vtkSDFMesher's output), and the SDF it
 * approximates: SetSDF(), else port 1 (optional), any data object carrying the SDF
 * (vtkSDFFieldData), else the mesh's own field data (vtkSDFMesher's output carries the
 * SDF it meshed). An SDF from data is evaluated at the request's UPDATE_TIME_STEP, else
 * at the time it carries (ParaView's "SDF Mesh Accuracy",
 * Plugin/ParaView/SDFTrace/SDFFilters.xml). Output: the input (shallow copy) with point arrays
 *   - "DistanceError": |sdf(v) - IsoValue| at each vertex v (a distance when the SDF is
 *     exact; a bound scaled by the Lipschitz constant otherwise),
 *   - "NormalError": the angle in degrees between the mesh normal at v (the input's
 *     point normals, else vtkPolyDataNormals' without splitting) and the SDF gradient,
 * and one-value field data arrays MaxDistanceError, RMSDistanceError, MaxNormalError,
 * RMSNormalError, NonManifoldEdges, BoundaryEdges (both counted by vtkFeatureEdges; a
 * closed manifold surface has none of either) and NormalsFlipped. The same numbers are
 * available from the getters after Update().
 *
 * Orientation: VTK's contour filters wind triangles towards decreasing values (into an
 * SDF's inside) while the SDF gradient points out. When the mesh normals point against
 * the gradient at most vertices, they are flipped before the angles are taken and
 * NormalsFlipped is 1, so a consistently inward mesh is not reported as 180 degrees
 * wrong; a mesh whose orientation is inconsistent still shows large angles.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFMeshAccuracy> accuracy;
 * accuracy->SetInputConnection(mesher->GetOutputPort());
 * accuracy->SetSDF(sdf);
 * accuracy->Update();
 * double worst = accuracy->GetMaxDistanceError();
 * @endcode
 * (Tools/sdftraceCompareCommand.cxx, `sdftrace compare`.)
 */
#ifndef vtkSDFMeshAccuracy_h
#define vtkSDFMeshAccuracy_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFMeshAccuracy : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFMeshAccuracy* New();
  vtkTypeMacro(vtkSDFMeshAccuracy, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The SDF the mesh approximates (takes precedence over port 1 and the mesh's SDF). */
  virtual void SetSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /** Port 1: a data object carrying the SDF (vtkSDFFieldData). */
  void SetSDFConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSDFData(vtkDataObject* data) { this->SetInputData(1, data); }
  ///@}

  ///@{
  /** The level the mesh represents (default 0). */
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /** Results of the last execution. */
  vtkGetMacro(MaxDistanceError, double);
  vtkGetMacro(RMSDistanceError, double);
  vtkGetMacro(MaxNormalError, double);
  vtkGetMacro(RMSNormalError, double);
  vtkGetMacro(NonManifoldEdges, vtkIdType);
  vtkGetMacro(BoundaryEdges, vtkIdType);
  vtkGetMacro(NormalsFlipped, bool);
  ///@}

  /** Includes the SDF's modification time. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSDFMeshAccuracy();
  ~vtkSDFMeshAccuracy() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkSDFNode* SDF = nullptr;
  double IsoValue = 0.0;
  double MaxDistanceError = 0.0;
  double RMSDistanceError = 0.0;
  double MaxNormalError = 0.0;
  double RMSNormalError = 0.0;
  vtkIdType NonManifoldEdges = 0;
  vtkIdType BoundaryEdges = 0;
  bool NormalsFlipped = false;

private:
  vtkSDFMeshAccuracy(const vtkSDFMeshAccuracy&) = delete;
  void operator=(const vtkSDFMeshAccuracy&) = delete;
};

#endif
