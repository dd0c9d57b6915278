#include "vtkSDFMeshAccuracy.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFeatureEdges.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSDFNode.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSDFSamplingUtilities.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkSDFMeshAccuracy);

namespace
{
using namespace sdftrace::sampling;

// Per vertex: the distance error, and the mesh normal and SDF gradient (both unit, or
// zero where undefined) whose angle is taken once the orientation is known.
struct VertexErrors
{
  const vtkSDFNode* SDF;
  vtkPoints* Points;
  vtkDataArray* MeshNormals;
  float Iso;
  float Step;
  float* Distance;
  std::vector<float>& Dot; // cosine of the angle, or 2 where a vector is zero

  void operator()(vtkIdType first, vtkIdType last)
  {
    double x[3], n[3];
    for (vtkIdType i = first; i < last; ++i)
    {
      this->Points->GetPoint(i, x);
      const glm::vec3 p(x[0], x[1], x[2]);
      this->Distance[i] = std::abs(this->SDF->Evaluate(p) - this->Iso);
      this->MeshNormals->GetTuple(i, n);
      glm::vec3 g = Gradient(this->SDF, p, this->Step);
      const double gl = glm::length(g);
      const double nl = vtkMath::Norm(n);
      this->Dot[i] = (gl > 0.0 && nl > 0.0)
        ? static_cast<float>((n[0] * g.x + n[1] * g.y + n[2] * g.z) / (gl * nl))
        : 2.0f;
    }
  }
};

vtkIdType CountEdges(vtkPolyData* mesh, bool boundary)
{
  vtkNew<vtkFeatureEdges> edges;
  edges->SetInputData(mesh);
  edges->SetBoundaryEdges(boundary);
  edges->SetNonManifoldEdges(!boundary);
  edges->FeatureEdgesOff();
  edges->ManifoldEdgesOff();
  edges->ColoringOff();
  edges->Update();
  return edges->GetOutput()->GetNumberOfLines();
}

void AddValue(vtkFieldData* fd, const char* name, double v)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(v);
  fd->AddArray(a);
}

// The mesh's own point normals when it has them, else polygon-averaged ones; no
// splitting, so that normal i belongs to point i. Null when they cannot be computed.
vtkSmartPointer<vtkDataArray> NormalsOf(vtkPolyData* mesh)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  vtkSmartPointer<vtkDataArray> normals = mesh->GetPointData()->GetNormals();
  if (normals && normals->GetNumberOfComponents() == 3 && normals->GetNumberOfTuples() == n)
  {
    return normals;
  }
  vtkNew<vtkPolyDataNormals> pn;
  pn->SetInputData(mesh);
  pn->SplittingOff();
  pn->ConsistencyOn();
  pn->AutoOrientNormalsOff();
  pn->ComputePointNormalsOn();
  pn->ComputeCellNormalsOff();
  pn->Update();
  normals = pn->GetOutput()->GetPointData()->GetNormals();
  return normals && normals->GetNumberOfTuples() == n ? normals : nullptr;
}
}

//------------------------------------------------------------------------------
vtkSDFMeshAccuracy::vtkSDFMeshAccuracy()
{
  // Port 1 (optional): data carrying the SDF.
  this->SetNumberOfInputPorts(2);
}

//------------------------------------------------------------------------------
int vtkSDFMeshAccuracy::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
vtkSDFMeshAccuracy::~vtkSDFMeshAccuracy()
{
  this->SetSDF(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkSDFMeshAccuracy, SDF, vtkSDFNode);

//------------------------------------------------------------------------------
vtkMTimeType vtkSDFMeshAccuracy::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->SDF)
  {
    t = std::max(t, this->SDF->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkSDFMeshAccuracy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->MaxDistanceError = this->RMSDistanceError = 0.0;
  this->MaxNormalError = this->RMSNormalError = 0.0;
  this->NonManifoldEdges = this->BoundaryEdges = 0;
  this->NormalsFlipped = false;
  if (!input || !output)
  {
    vtkErrorMacro(<< "no input mesh");
    return 0;
  }
  // SetSDF()'s tree, else the one port 1 carries, else the mesh's own (vtkSDFMesher's
  // output carries the SDF it meshed).
  vtkDataObject* carrier = sdftrace::pipeline::GetInput(inputVector[1]);
  sdftrace::pipeline::InputSDF in;
  std::string why;
  if (!sdftrace::pipeline::Resolve(
        this->SDF, carrier ? carrier : input, outputVector->GetInformationObject(0), in, why))
  {
    vtkErrorMacro(<< (carrier ? "The SDF input: "
                              : "no SDF: call SetSDF() or connect one (port "
                                "1); the mesh: ")
                  << why);
    return 0;
  }
  vtkSDFNode* sdf = in.Node;
  if (!sdf->Validate(why))
  {
    vtkErrorMacro(<< "the SDF is incomplete: " << why);
    return 0;
  }
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  if (n == 0)
  {
    vtkWarningMacro(<< "the mesh has no points");
    return 1;
  }

  vtkSmartPointer<vtkDataArray> normals = NormalsOf(input);
  if (!normals)
  {
    vtkErrorMacro(<< "cannot compute the mesh's normals");
    return 0;
  }

  sdf->Update();
  double bounds[6];
  input->GetBounds(bounds);
  double reach = 0.0, diagonal = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    reach = std::max({ reach, std::abs(bounds[2 * a]), std::abs(bounds[2 * a + 1]) });
    diagonal += (bounds[2 * a + 1] - bounds[2 * a]) * (bounds[2 * a + 1] - bounds[2 * a]);
  }
  diagonal = std::sqrt(diagonal);

  vtkNew<vtkFloatArray> distance;
  distance->SetName("DistanceError");
  distance->SetNumberOfTuples(n);
  std::vector<float> dots(static_cast<size_t>(n));
  VertexErrors work{ sdf, input->GetPoints(), normals, static_cast<float>(this->IsoValue),
    static_cast<float>(std::max({ 1e-4 * diagonal, 1e-5 * reach, 1e-12 })), distance->GetPointer(0),
    dots };
  RunParallel([&]() { vtkSMPTools::For(0, n, work); });

  // Orientation by majority, then the angles.
  vtkIdType against = 0, defined = 0;
  for (float d : dots)
  {
    if (d <= 1.5f)
    {
      ++defined;
      against += d < 0.0f ? 1 : 0;
    }
  }
  this->NormalsFlipped = 2 * against > defined;
  vtkNew<vtkFloatArray> angle;
  angle->SetName("NormalError");
  angle->SetNumberOfTuples(n);
  double sumD2 = 0.0, sumA2 = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double d = distance->GetValue(i);
    this->MaxDistanceError = std::max(this->MaxDistanceError, d);
    sumD2 += d * d;
    float c = dots[static_cast<size_t>(i)];
    if (c > 1.5f)
    {
      angle->SetValue(i, 0.0f); // no normal or no gradient here: no angle to report
      continue;
    }
    c = std::max(-1.0f, std::min(1.0f, this->NormalsFlipped ? -c : c));
    const double a = vtkMath::DegreesFromRadians(std::acos(static_cast<double>(c)));
    angle->SetValue(i, static_cast<float>(a));
    this->MaxNormalError = std::max(this->MaxNormalError, a);
    sumA2 += a * a;
  }
  this->RMSDistanceError = std::sqrt(sumD2 / n);
  this->RMSNormalError = defined > 0 ? std::sqrt(sumA2 / defined) : 0.0;
  output->GetPointData()->AddArray(distance);
  output->GetPointData()->AddArray(angle);

  if (input->GetNumberOfCells() > 0)
  {
    this->BoundaryEdges = CountEdges(input, true);
    this->NonManifoldEdges = CountEdges(input, false);
  }

  vtkFieldData* fd = output->GetFieldData();
  AddValue(fd, "MaxDistanceError", this->MaxDistanceError);
  AddValue(fd, "RMSDistanceError", this->RMSDistanceError);
  AddValue(fd, "MaxNormalError", this->MaxNormalError);
  AddValue(fd, "RMSNormalError", this->RMSNormalError);
  AddValue(fd, "NonManifoldEdges", static_cast<double>(this->NonManifoldEdges));
  AddValue(fd, "BoundaryEdges", static_cast<double>(this->BoundaryEdges));
  AddValue(fd, "NormalsFlipped", this->NormalsFlipped ? 1.0 : 0.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMeshAccuracy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "MaxDistanceError: " << this->MaxDistanceError << "\n";
  os << indent << "RMSDistanceError: " << this->RMSDistanceError << "\n";
  os << indent << "MaxNormalError: " << this->MaxNormalError << "\n";
  os << indent << "RMSNormalError: " << this->RMSNormalError << "\n";
  os << indent << "NonManifoldEdges: " << this->NonManifoldEdges << "\n";
  os << indent << "BoundaryEdges: " << this->BoundaryEdges << "\n";
  os << indent << "NormalsFlipped: " << this->NormalsFlipped << "\n";
}
