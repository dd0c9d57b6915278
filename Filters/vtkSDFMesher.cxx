#include "vtkSDFMesher.h"

#include "vtkCellArray.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSDFNode.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSDFSampler.h"
#include "vtkSDFSamplingUtilities.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <new>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSDFMesher);

namespace
{
using namespace sdftrace::sampling;

// The grid's cells cut two ways: blocks of B^3 cells, the unit of the distance test, and
// bricks of S^3 cells (S a multiple of B), the unit of contouring. Along an axis, brick b
// holds cells [b S, min((b + 1) S, cells)), that is points b S .. min((b + 1) S, cells):
// neighbouring bricks share a layer of points.
struct Layout
{
  int B;
  int S;
  int Cells[3];
  int Bricks[3];
  int Z0 = 0; // the cells of the piece along z: [Z0, Z1)
  int Z1 = 0;

  Layout(const Grid& g, int block, int brick, int piece, int pieces)
    : B(block)
    , S(std::max(block, (brick + block - 1) / block * block))
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Cells[a] = std::max(0, g.Dimension(a) - 1);
    }
    // Pieces split the block layers along z; each piece cuts its own bricks.
    const long long layers = (this->Cells[2] + block - 1) / block;
    this->Z0 =
      static_cast<int>(std::min<long long>(layers * piece / pieces * block, this->Cells[2]));
    this->Z1 =
      static_cast<int>(std::min<long long>(layers * (piece + 1) / pieces * block, this->Cells[2]));
    this->Bricks[0] = (this->Cells[0] + this->S - 1) / this->S;
    this->Bricks[1] = (this->Cells[1] + this->S - 1) / this->S;
    this->Bricks[2] = (this->Z1 - this->Z0 + this->S - 1) / this->S;
  }
  // First and last point of brick b along axis a, counted from the whole extent's start.
  int First(int a, int b) const { return (a == 2 ? this->Z0 : 0) + b * this->S; }
  int Last(int a, int b) const
  {
    return std::min(
      (a == 2 ? this->Z0 : 0) + (b + 1) * this->S, a == 2 ? this->Z1 : this->Cells[a]);
  }
};

// Per brick: tests the brick, then its blocks; samples the points of the kept blocks
// (each once), fills the other points with a value of the sign their blocks were proven
// to have, and contours the brick with vtkFlyingEdges3D. A cell of a skipped block has
// corners of one sign only (exact values or fills), so it makes no triangle, as in the
// dense grid; a cell of a kept block has exact corners, so it makes the dense grid's
// triangles, at the same positions.
struct ContourBricks
{
  const vtkSDFNode* SDF;
  const Grid& G;
  const Layout& L;
  double Lipschitz;
  double Iso;
  std::vector<vtkSmartPointer<vtkPolyData>>& Parts;
  std::atomic<vtkIdType> Kept{ 0 };
  std::atomic<vtkIdType> Evaluations{ 0 };
  std::atomic<vtkIdType> LargestBrick{ 0 };
  // The pieces' memory: once it passes Budget the bricks left are not contoured.
  double Budget = std::numeric_limits<double>::infinity();
  std::atomic<long long> PieceBytes{ 0 };
  std::atomic<bool> OverBudget{ false };

  ContourBricks(const vtkSDFNode* sdf, const Grid& g, const Layout& l, double lipschitz, double iso,
    std::vector<vtkSmartPointer<vtkPolyData>>& parts)
    : SDF(sdf)
    , G(g)
    , L(l)
    , Lipschitz(lipschitz)
    , Iso(iso)
    , Parts(parts)
  {
  }

  void operator()(vtkIdType first, vtkIdType last)
  {
    const vtkIdType nx = this->L.Bricks[0];
    const vtkIdType ny = this->L.Bricks[1];
    const int B = this->L.B;
    // A fill differs from the iso-value in float, whatever its magnitude.
    const float fillStep = static_cast<float>(std::max(1e-3, 1e-3 * std::abs(this->Iso)));
    std::vector<signed char> state;
    std::vector<unsigned char> exact;
    std::vector<glm::vec3> points;
    std::vector<float> exactValues;
    for (vtkIdType b = first; b < last && !this->OverBudget; ++b)
    {
      const int bijk[3] = { static_cast<int>(b % nx), static_cast<int>((b / nx) % ny),
        static_cast<int>(b / (nx * ny)) };
      int lo[3], hi[3], dims[3], nb[3];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = this->G.WholeExtent[2 * a] + this->L.First(a, bijk[a]);
        hi[a] = this->G.WholeExtent[2 * a] + this->L.Last(a, bijk[a]);
        dims[a] = hi[a] - lo[a] + 1;
        nb[a] = (hi[a] - lo[a] + B - 1) / B;
      }
      float centre;
      ++this->Evaluations;
      if (BoxIsOutside(this->SDF, this->G, lo, hi, this->Lipschitz, this->Iso, 0.0, centre))
      {
        continue;
      }

      // The blocks: 0 where the surface may pass, else the sign of value - iso.
      state.assign(static_cast<size_t>(nb[0]) * nb[1] * nb[2], 0);
      vtkIdType kept = 0;
      for (int k = 0; k < nb[2]; ++k)
      {
        for (int j = 0; j < nb[1]; ++j)
        {
          for (int i = 0; i < nb[0]; ++i)
          {
            const int blo[3] = { lo[0] + i * B, lo[1] + j * B, lo[2] + k * B };
            const int bhi[3] = { std::min(blo[0] + B, hi[0]), std::min(blo[1] + B, hi[1]),
              std::min(blo[2] + B, hi[2]) };
            signed char& st = state[(static_cast<size_t>(k) * nb[1] + j) * nb[0] + i];
            if (BoxIsOutside(this->SDF, this->G, blo, bhi, this->Lipschitz, this->Iso, 0.0, centre))
            {
              st = centre > this->Iso ? 1 : -1;
            }
            else
            {
              ++kept;
            }
          }
        }
      }
      this->Evaluations += static_cast<vtkIdType>(state.size());
      if (kept == 0)
      {
        continue;
      }
      this->Kept += kept;

      // Points of kept blocks (closed boxes) are evaluated, the others filled.
      const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2];
      exact.assign(static_cast<size_t>(n), 0);
      for (int k = 0; k < nb[2]; ++k)
      {
        for (int j = 0; j < nb[1]; ++j)
        {
          for (int i = 0; i < nb[0]; ++i)
          {
            if (state[(static_cast<size_t>(k) * nb[1] + j) * nb[0] + i] != 0)
            {
              continue;
            }
            const int i1 = std::min((i + 1) * B, dims[0] - 1);
            const int j1 = std::min((j + 1) * B, dims[1] - 1);
            const int k1 = std::min((k + 1) * B, dims[2] - 1);
            for (int pk = k * B; pk <= k1; ++pk)
            {
              for (int pj = j * B; pj <= j1; ++pj)
              {
                unsigned char* row =
                  exact.data() + (static_cast<size_t>(pk) * dims[1] + pj) * dims[0];
                std::fill(row + i * B, row + i1 + 1, static_cast<unsigned char>(1));
              }
            }
          }
        }
      }
      vtkNew<vtkFloatArray> values;
      values->SetName("Distance");
      values->SetNumberOfTuples(n);
      float* v = values->GetPointer(0);
      // The exact points go through the tree in batches (one virtual call per node per
      // batch); the others get their block's fill value.
      points.clear();
      vtkIdType id = 0;
      for (int k = 0; k < dims[2]; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          for (int i = 0; i < dims[0]; ++i, ++id)
          {
            if (exact[static_cast<size_t>(id)])
            {
              points.push_back(GridPoint(this->G, lo[0] + i, lo[1] + j, lo[2] + k));
            }
          }
        }
      }
      exactValues.resize(points.size());
      this->SDF->EvaluateMany(points.data(), exactValues.data(), points.size());
      const vtkIdType evaluated = static_cast<vtkIdType>(points.size());
      size_t at = 0;
      id = 0;
      for (int k = 0; k < dims[2]; ++k)
      {
        const int kb = std::min(k / B, nb[2] - 1);
        for (int j = 0; j < dims[1]; ++j)
        {
          const int jb = std::min(j / B, nb[1] - 1);
          for (int i = 0; i < dims[0]; ++i, ++id)
          {
            if (exact[static_cast<size_t>(id)])
            {
              v[id] = exactValues[at++];
            }
            else
            {
              const int ib = std::min(i / B, nb[0] - 1);
              const signed char st = state[(static_cast<size_t>(kb) * nb[1] + jb) * nb[0] + ib];
              v[id] = static_cast<float>(this->Iso) + static_cast<float>(st) * fillStep;
            }
          }
        }
      }
      this->Evaluations += evaluated;
      vtkIdType largest = this->LargestBrick;
      while (n > largest && !this->LargestBrick.compare_exchange_weak(largest, n))
      {
      }

      // The brick's image has the whole grid's origin and spacing and its own extent, so
      // vtkFlyingEdges3D places its points exactly as it would in the whole image.
      int ext[6] = { lo[0], hi[0], lo[1], hi[1], lo[2], hi[2] };
      vtkNew<vtkImageData> image;
      image->SetExtent(ext);
      image->SetOrigin(this->G.Origin);
      image->SetSpacing(this->G.Spacing);
      image->GetPointData()->SetScalars(values);
      vtkNew<vtkFlyingEdges3D> contour;
      contour->SetInputData(image);
      contour->SetValue(0, this->Iso);
      contour->ComputeNormalsOff();
      contour->ComputeGradientsOff();
      contour->ComputeScalarsOff();
      contour->Update();
      vtkPolyData* piece = contour->GetOutput();
      if (piece->GetNumberOfCells() > 0)
      {
        this->Parts[static_cast<size_t>(b)] = piece;
        const long long bytes = static_cast<long long>(piece->GetActualMemorySize()) * 1024;
        if (static_cast<double>(this->PieceBytes += bytes) > this->Budget)
        {
          this->OverBudget = true;
        }
      }
    }
  }
};

// Reverses the winding of triangles in place: vtkFlyingEdges3D winds them towards
// decreasing values, into the SDF's inside, and the output faces outwards. A parallel
// swap of two ids per triangle; vtkReverseSense does the same serially, with a copy.
template <typename Id>
struct ReverseTriangles
{
  Id* Connectivity;
  void operator()(vtkIdType first, vtkIdType last)
  {
    for (vtkIdType c = first; c < last; ++c)
    {
      std::swap(this->Connectivity[3 * c + 1], this->Connectivity[3 * c + 2]);
    }
  }
};

void Reverse(vtkPolyData* pd)
{
  vtkCellArray* polys = pd->GetPolys();
  const vtkIdType n = polys->GetNumberOfCells();
  if (polys->IsStorage64Bit())
  {
    ReverseTriangles<vtkTypeInt64> r{ polys->GetConnectivityArray64()->GetPointer(0) };
    vtkSMPTools::For(0, n, r);
  }
  else
  {
    ReverseTriangles<vtkTypeInt32> r{ polys->GetConnectivityArray32()->GetPointer(0) };
    vtkSMPTools::For(0, n, r);
  }
  polys->Modified();
}

// Concatenates the bricks' triangle meshes into one, reversing the winding on the way.
// Written by hand, in parallel, because vtkAppendPolyData + vtkReverseSense ran serially
// over hundreds of small inputs and took a third of the sparse path's time.
struct Concatenate
{
  const std::vector<vtkPolyData*>& Parts;
  std::vector<vtkIdType> PointStart;
  std::vector<vtkIdType> CellStart;
  float* Points = nullptr;
  vtkIdType* Connectivity = nullptr;

  explicit Concatenate(const std::vector<vtkPolyData*>& parts)
    : Parts(parts)
    , PointStart(parts.size() + 1, 0)
    , CellStart(parts.size() + 1, 0)
  {
    for (size_t i = 0; i < parts.size(); ++i)
    {
      this->PointStart[i + 1] = this->PointStart[i] + parts[i]->GetNumberOfPoints();
      this->CellStart[i + 1] = this->CellStart[i] + parts[i]->GetNumberOfPolys();
    }
  }

  template <typename Id>
  void CopyCells(const Id* src, vtkIdType n, vtkIdType offset, vtkIdType* dst)
  {
    for (vtkIdType c = 0; c < n; ++c)
    {
      dst[3 * c] = static_cast<vtkIdType>(src[3 * c]) + offset;
      dst[3 * c + 1] = static_cast<vtkIdType>(src[3 * c + 2]) + offset;
      dst[3 * c + 2] = static_cast<vtkIdType>(src[3 * c + 1]) + offset;
    }
  }

  void operator()(vtkIdType first, vtkIdType last)
  {
    for (vtkIdType p = first; p < last; ++p)
    {
      vtkPolyData* pd = this->Parts[static_cast<size_t>(p)];
      const vtkIdType np = pd->GetNumberOfPoints();
      float* xyz = this->Points + 3 * this->PointStart[static_cast<size_t>(p)];
      if (auto* f = vtkFloatArray::FastDownCast(pd->GetPoints()->GetData()))
      {
        std::copy(f->GetPointer(0), f->GetPointer(0) + 3 * np, xyz);
      }
      else
      {
        for (vtkIdType i = 0; i < np; ++i)
        {
          double x[3];
          pd->GetPoint(i, x);
          xyz[3 * i] = static_cast<float>(x[0]);
          xyz[3 * i + 1] = static_cast<float>(x[1]);
          xyz[3 * i + 2] = static_cast<float>(x[2]);
        }
      }
      vtkCellArray* polys = pd->GetPolys();
      const vtkIdType nc = polys->GetNumberOfCells();
      vtkIdType* dst = this->Connectivity + 3 * this->CellStart[static_cast<size_t>(p)];
      const vtkIdType offset = this->PointStart[static_cast<size_t>(p)];
      if (polys->IsStorage64Bit())
      {
        this->CopyCells(polys->GetConnectivityArray64()->GetPointer(0), nc, offset, dst);
      }
      else
      {
        this->CopyCells(polys->GetConnectivityArray32()->GetPointer(0), nc, offset, dst);
      }
    }
  }

  vtkSmartPointer<vtkPolyData> Execute()
  {
    const vtkIdType np = this->PointStart.back();
    const vtkIdType nc = this->CellStart.back();
    vtkNew<vtkFloatArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(np);
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfValues(3 * nc);
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfValues(nc + 1);
    this->Points = xyz->GetPointer(0);
    this->Connectivity = connectivity->GetPointer(0);
    vtkSMPTools::For(0, static_cast<vtkIdType>(this->Parts.size()), 1, *this);
    vtkIdType* o = offsets->GetPointer(0);
    vtkSMPTools::For(0, nc + 1,
      [o](vtkIdType first, vtkIdType last)
      {
        for (vtkIdType c = first; c < last; ++c)
        {
          o[c] = 3 * c;
        }
      });
    auto out = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetData(xyz);
    out->SetPoints(points);
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    out->SetPolys(polys);
    return out;
  }
};

// Unit SDF gradients at the points (the surface's outward normals).
struct PointNormals
{
  const vtkSDFNode* SDF;
  vtkPoints* Points;
  float* Normals;
  float Step;

  void operator()(vtkIdType first, vtkIdType last)
  {
    double x[3];
    for (vtkIdType i = first; i < last; ++i)
    {
      this->Points->GetPoint(i, x);
      glm::vec3 g = Gradient(this->SDF, glm::vec3(x[0], x[1], x[2]), this->Step);
      const float len = glm::length(g);
      g = len > 0.0f ? g / len : glm::vec3(0.0f);
      this->Normals[3 * i] = g.x;
      this->Normals[3 * i + 1] = g.y;
      this->Normals[3 * i + 2] = g.z;
    }
  }
};

// The sparse path: contours the bricks the surface may cross and joins their pieces.
// Null, with error set, when the bricks' bookkeeping or the pieces do not fit in memory:
// the pieces may take a third of it, the rest is for joining, merging and normals.
vtkSmartPointer<vtkPolyData> ContourSparse(vtkSDFNode* sdf, const Grid& g, const Layout& layout,
  double iso, double memoryLimit, std::string& error, vtkIdType& kept, vtkIdType& evaluations,
  vtkIdType& gridBytes)
{
  const vtkIdType bricks =
    static_cast<vtkIdType>(layout.Bricks[0]) * layout.Bricks[1] * layout.Bricks[2];
  const double bookkeeping = static_cast<double>(bricks) * sizeof(vtkSmartPointer<vtkPolyData>);
  std::ostringstream what;
  what << "the list of its " << static_cast<double>(bricks)
       << " bricks (SampleDimensions, Spacing)";
  if (!CheckMemory(bookkeeping, memoryLimit, error, what.str()))
  {
    return nullptr;
  }
  std::string limit;
  double budget = AvailableMemory(limit);
  if (memoryLimit > 0.0 && (!(budget > 0.0) || memoryLimit * 1024.0 * 1024.0 < budget))
  {
    budget = memoryLimit * 1024.0 * 1024.0;
    limit = "memory limit (MemoryLimit)";
  }
  std::vector<vtkSmartPointer<vtkPolyData>> parts(static_cast<size_t>(bricks));
  ContourBricks contour(sdf, g, layout, sdf->GetLipschitz(), iso, parts);
  if (budget > 0.0)
  {
    contour.Budget = (budget - bookkeeping) / 3.0;
  }
  vtkSMPTools::For(0, bricks, 1, contour);
  if (contour.OverBudget)
  {
    error = "the surface needs more than " + FormatMiB(contour.Budget) + ", a third of the " +
      FormatMiB(budget) + " of " + limit + ": lower SampleDimensions or raise Spacing";
    return nullptr;
  }
  kept = contour.Kept;
  evaluations = contour.Evaluations;
  gridBytes = static_cast<vtkIdType>(contour.LargestBrick) *
    static_cast<vtkIdType>(sizeof(float) + 1) * vtkSMPTools::GetEstimatedNumberOfThreads();
  std::vector<vtkPolyData*> nonEmpty;
  for (const auto& p : parts)
  {
    if (p)
    {
      nonEmpty.push_back(p);
    }
  }
  return Concatenate(nonEmpty).Execute();
}

// The dense path: vtkSDFSampler over the layout's layers (the same float points as the
// sparse path), contoured by vtkFlyingEdges3D. Null with error on failure.
vtkSmartPointer<vtkPolyData> ContourDense(vtkSDFNode* sdf, const Grid& g, const GridSettings& s,
  const Layout& layout, double iso, double memoryLimit, std::string& error, vtkIdType& evaluations,
  vtkIdType& gridBytes)
{
  const int ext[6] = { g.WholeExtent[0], g.WholeExtent[1], g.WholeExtent[2], g.WholeExtent[3],
    g.WholeExtent[4] + layout.Z0, g.WholeExtent[4] + layout.Z1 };
  const double bytes = static_cast<double>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) *
    (ext[5] - ext[4] + 1) * sizeof(float);
  if (!CheckMemory(bytes, memoryLimit, error))
  {
    error = "cannot mesh densely (SampleDimensions, Spacing): " + error;
    return nullptr;
  }
  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(sdf);
  sampler->SetUseSDFBounds(s.UseSDFBounds);
  if (!s.UseSDFBounds)
  {
    sampler->SetModelBounds(s.ModelBounds);
  }
  sampler->SetBoundsPadding(s.BoundsPadding);
  sampler->SetSampleDimensions(s.SampleDimensions);
  sampler->SetSpacing(s.Spacing);
  sampler->SetMemoryLimit(memoryLimit);
  sampler->UpdateExtent(ext);
  vtkImageData* image = sampler->GetOutput();
  if (!image->GetPointData()->GetScalars())
  {
    error = "sampling the grid failed";
    return nullptr;
  }
  evaluations = image->GetNumberOfPoints();
  gridBytes = static_cast<vtkIdType>(bytes);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(image);
  contour->SetValue(0, iso);
  contour->ComputeNormalsOff();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  Reverse(surface);
  return surface;
}

// Point normals "Normals" (PointNormals), with a step of a tenth of a voxel, but not below
// what float coordinates of the grid resolve.
void AddPointNormals(vtkSDFNode* sdf, const Grid& g, vtkPolyData* surface)
{
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(surface->GetNumberOfPoints());
  double reach = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    reach = std::max({ reach, std::abs(g.Origin[a]),
      std::abs(g.Origin[a] + g.WholeExtent[2 * a + 1] * g.Spacing[a]) });
  }
  PointNormals work{ sdf, surface->GetPoints(), normals->GetPointer(0),
    static_cast<float>(std::max(0.1 * g.MinimumSpacing(), 1e-5 * reach)) };
  vtkSMPTools::For(0, surface->GetNumberOfPoints(), work);
  surface->GetPointData()->SetNormals(normals);
}
}

//------------------------------------------------------------------------------
vtkSDFMesher::vtkSDFMesher()
{
  this->SetNumberOfInputPorts(1);
}

//------------------------------------------------------------------------------
vtkSDFMesher::~vtkSDFMesher()
{
  this->SetSDF(nullptr);
}

//------------------------------------------------------------------------------
vtkSDFGridPropertiesImplementationMacro(vtkSDFMesher);

//------------------------------------------------------------------------------
int vtkSDFMesher::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // Pieces hold disjoint block layers, so any piece request can be met.
  outputVector->GetInformationObject(0)->Set(CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFMesher::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->NumberOfBlocks = 0;
  this->NumberOfBandBlocks = 0;
  this->NumberOfEvaluations = 0;
  this->GridBytes = 0;
  if (!std::isfinite(this->IsoValue))
  {
    vtkErrorMacro(<< "the iso-value must be a finite number");
    return 0;
  }
  GridRequest<vtkPolyData> r;
  if (!r.Start(this, inputVector, outputVector))
  {
    vtkErrorMacro(<< r.Error);
    return 0;
  }
  r.In.Node->Update();

  // This piece's block layers along z.
  int piece = 0;
  int pieces = 1;
  if (r.OutInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = r.OutInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    pieces =
      std::max(1, r.OutInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }
  const Layout layout(r.G, this->BlockSize, this->BrickSize, piece, pieces);
  const vtkIdType bricks =
    static_cast<vtkIdType>(layout.Bricks[0]) * layout.Bricks[1] * layout.Bricks[2];
  if (bricks == 0)
  {
    return 1; // no cells (a flat grid) or nothing for this piece
  }
  this->NumberOfBlocks = static_cast<vtkIdType>((layout.Cells[0] + layout.B - 1) / layout.B) *
    ((layout.Cells[1] + layout.B - 1) / layout.B) *
    ((layout.Z1 - layout.Z0 + layout.B - 1) / layout.B);

  vtkSmartPointer<vtkPolyData> surface;
  bool failed = false;
  RunParallel(
    [&]()
    {
      if (this->Sparse)
      {
        surface = ContourSparse(r.In.Node.Get(), r.G, layout, this->IsoValue, this->MemoryLimit,
          r.Error, this->NumberOfBandBlocks, this->NumberOfEvaluations, this->GridBytes);
        if (!surface)
        {
          vtkErrorMacro(<< "cannot mesh sparsely: " << r.Error);
          failed = true;
          return;
        }
      }
      else
      {
        surface = ContourDense(r.In.Node.Get(), r.G, r.Settings, layout, this->IsoValue,
          this->MemoryLimit, r.Error, this->NumberOfEvaluations, this->GridBytes);
        if (!surface)
        {
          vtkErrorMacro(<< r.Error);
          failed = true;
          return;
        }
        this->NumberOfBandBlocks = this->NumberOfBlocks;
      }

      if (this->MergePoints && surface->GetNumberOfPoints() > 0)
      {
        vtkNew<vtkStaticCleanPolyData> clean;
        clean->SetInputData(surface);
        clean->ToleranceIsAbsoluteOn();
        clean->SetAbsoluteTolerance(0.0);
        clean->Update();
        surface = clean->GetOutput();
      }
      if (this->ComputeNormals && surface->GetNumberOfPoints() > 0)
      {
        AddPointNormals(r.In.Node.Get(), r.G, surface);
      }
    });
  if (failed)
  {
    return 0;
  }
  r.Data->ShallowCopy(surface);
  sdftrace::pipeline::PassOn(r.In, sdftrace::pipeline::GetInput(inputVector[0]), r.Data);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->PrintGridProperties(os, indent);
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "Sparse: " << this->Sparse << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "BrickSize: " << this->BrickSize << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
  os << indent << "MergePoints: " << this->MergePoints << "\n";
  os << indent << "NumberOfBlocks: " << this->NumberOfBlocks << "\n";
  os << indent << "NumberOfBandBlocks: " << this->NumberOfBandBlocks << "\n";
  os << indent << "NumberOfEvaluations: " << this->NumberOfEvaluations << "\n";
  os << indent << "GridBytes: " << this->GridBytes << "\n";
}
