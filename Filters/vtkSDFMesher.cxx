#include "vtkSDFMesher.h"

#include "vtkCellArray.h"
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
#include "vtkSDFSampler.h"
#include "vtkSDFSamplingUtilities.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStaticCleanPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <vector>

vtkStandardNewMacro(vtkSDFMesher);

namespace
{
using namespace sdftrace::sampling;

// A run of consecutive kept blocks along x: blocks I0..I1 of row (J, K).
struct Run
{
  int I0, I1, J, K;
};

// Cell blocks: block b along an axis holds cells [b B, min((b + 1) B, cells)) and so the
// points b B .. min((b + 1) B, cells), one point shared with each neighbour.
struct CellBlocks
{
  int B;
  int Cells[3];
  int Count[3];

  CellBlocks(const Grid& g, int b)
    : B(b)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Cells[a] = std::max(0, g.Dimension(a) - 1);
      this->Count[a] = (this->Cells[a] + b - 1) / b;
    }
  }
  int First(const Grid& g, int a, int block) const
  {
    return g.WholeExtent[2 * a] + block * this->B;
  }
  int Last(const Grid& g, int a, int block) const
  {
    return g.WholeExtent[2 * a] + std::min((block + 1) * this->B, this->Cells[a]);
  }
};

// Marks the blocks of layers K0..K1 that may hold the iso-surface.
struct ClassifyBlocks
{
  const vtkSDFNode* SDF;
  const Grid& G;
  const CellBlocks& Blocks;
  int K0;
  double Lipschitz;
  double Iso;
  std::vector<unsigned char>& Keep;

  void operator()(vtkIdType first, vtkIdType last)
  {
    const vtkIdType nx = this->Blocks.Count[0];
    const vtkIdType ny = this->Blocks.Count[1];
    for (vtkIdType b = first; b < last; ++b)
    {
      const int bijk[3] = { static_cast<int>(b % nx), static_cast<int>((b / nx) % ny),
        static_cast<int>(b / (nx * ny)) + this->K0 };
      int lo[3], hi[3];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = this->Blocks.First(this->G, a, bijk[a]);
        hi[a] = this->Blocks.Last(this->G, a, bijk[a]);
      }
      float centre;
      this->Keep[b] =
        BoxIsOutside(this->SDF, this->G, lo, hi, this->Lipschitz, this->Iso, 0.0, centre) ? 0 : 1;
    }
  }
};

// Samples and contours runs of kept blocks, each into its own polydata.
struct ContourRuns
{
  const vtkSDFNode* SDF;
  const Grid& G;
  const CellBlocks& Blocks;
  const std::vector<Run>& Runs;
  double Iso;
  std::vector<vtkSmartPointer<vtkPolyData>>& Pieces;
  std::atomic<vtkIdType> Evaluations{ 0 };
  std::atomic<vtkIdType> LargestRun{ 0 };

  ContourRuns(const vtkSDFNode* sdf, const Grid& g, const CellBlocks& blocks,
    const std::vector<Run>& runs, double iso, std::vector<vtkSmartPointer<vtkPolyData>>& pieces)
    : SDF(sdf)
    , G(g)
    , Blocks(blocks)
    , Runs(runs)
    , Iso(iso)
    , Pieces(pieces)
  {
  }

  void operator()(vtkIdType first, vtkIdType last)
  {
    for (vtkIdType r = first; r < last; ++r)
    {
      const Run& run = this->Runs[r];
      const int ext[6] = { this->Blocks.First(this->G, 0, run.I0),
        this->Blocks.Last(this->G, 0, run.I1), this->Blocks.First(this->G, 1, run.J),
        this->Blocks.Last(this->G, 1, run.J), this->Blocks.First(this->G, 2, run.K),
        this->Blocks.Last(this->G, 2, run.K) };
      const vtkIdType n =
        static_cast<vtkIdType>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * (ext[5] - ext[4] + 1);
      vtkNew<vtkFloatArray> values;
      values->SetName("Distance");
      values->SetNumberOfTuples(n);
      SampleExtent(this->SDF, this->G, ext, values->GetPointer(0));
      this->Evaluations += n;
      vtkIdType largest = this->LargestRun;
      while (n > largest && !this->LargestRun.compare_exchange_weak(largest, n))
      {
      }

      // The run's image has the whole grid's origin and spacing and its own extent, so
      // vtkFlyingEdges3D places its points exactly as it would in the whole image.
      vtkNew<vtkImageData> image;
      image->SetExtent(const_cast<int*>(ext));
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
      if (contour->GetOutput()->GetNumberOfCells() > 0)
      {
        this->Pieces[r] = contour->GetOutput();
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

// Concatenates the runs' triangle meshes into one, reversing the winding on the way.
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

  vtkSmartPointer<vtkPolyData> Run()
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
}

//------------------------------------------------------------------------------
vtkSDFMesher::vtkSDFMesher()
{
  this->SetNumberOfInputPorts(0);
}

//------------------------------------------------------------------------------
vtkSDFMesher::~vtkSDFMesher()
{
  this->SetSDF(nullptr);
}

//------------------------------------------------------------------------------
vtkCxxSetObjectMacro(vtkSDFMesher, SDF, vtkSDFNode);

//------------------------------------------------------------------------------
void vtkSDFMesher::SetModelBounds(double x0, double x1, double y0, double y1, double z0, double z1)
{
  const double b[6] = { x0, x1, y0, y1, z0, z1 };
  this->SetModelBounds(b);
}

//------------------------------------------------------------------------------
void vtkSDFMesher::SetModelBounds(const double bounds[6])
{
  if (!this->UseSDFBounds && std::equal(bounds, bounds + 6, this->ModelBounds))
  {
    return;
  }
  std::copy(bounds, bounds + 6, this->ModelBounds);
  this->UseSDFBounds = false;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSDFMesher::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->SDF)
  {
    t = std::max(t, this->SDF->GetMTime());
  }
  return t;
}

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
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  this->NumberOfBlocks = 0;
  this->NumberOfBandBlocks = 0;
  this->NumberOfEvaluations = 0;
  this->GridBytes = 0;
  if (!output)
  {
    vtkErrorMacro(<< "no output polydata");
    return 0;
  }
  output->Initialize();

  GridSettings s;
  s.UseSDFBounds = this->UseSDFBounds;
  std::copy(this->ModelBounds, this->ModelBounds + 6, s.ModelBounds);
  s.BoundsPadding = this->BoundsPadding;
  std::copy(this->SampleDimensions, this->SampleDimensions + 3, s.SampleDimensions);
  std::copy(this->Spacing, this->Spacing + 3, s.Spacing);
  Grid g;
  std::string error;
  if (!ComputeGrid(s, this->SDF, g, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  if (!std::isfinite(this->IsoValue))
  {
    vtkErrorMacro(<< "the iso-value must be a finite number");
    return 0;
  }
  this->SDF->Update();

  // This piece's block layers along z.
  int piece = 0;
  int pieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
    pieces = std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
  }
  const CellBlocks blocks(g, this->BlockSize);
  const int k0 = static_cast<int>(static_cast<long long>(blocks.Count[2]) * piece / pieces);
  const int k1 = static_cast<int>(static_cast<long long>(blocks.Count[2]) * (piece + 1) / pieces);
  const vtkIdType layer = static_cast<vtkIdType>(blocks.Count[0]) * blocks.Count[1];
  this->NumberOfBlocks = layer * (k1 - k0);
  if (this->NumberOfBlocks == 0)
  {
    return 1; // no cells (a flat grid) or nothing for this piece
  }

  vtkSmartPointer<vtkPolyData> surface;
  bool failed = false;
  RunParallel(
    [&]()
    {
      if (this->Sparse)
      {
        std::vector<unsigned char> keep(static_cast<size_t>(this->NumberOfBlocks), 0);
        ClassifyBlocks classify{ this->SDF, g, blocks, k0, this->SDF->GetLipschitz(),
          this->IsoValue, keep };
        vtkSMPTools::For(0, this->NumberOfBlocks, classify);

        std::vector<Run> runs;
        for (int k = k0; k < k1; ++k)
        {
          for (int j = 0; j < blocks.Count[1]; ++j)
          {
            const size_t row =
              static_cast<size_t>(((k - k0) * blocks.Count[1] + j) * blocks.Count[0]);
            for (int i = 0; i < blocks.Count[0]; ++i)
            {
              if (!keep[row + i])
              {
                continue;
              }
              int last = i;
              while (last + 1 < blocks.Count[0] && keep[row + last + 1])
              {
                ++last;
              }
              runs.push_back(Run{ i, last, j, k });
              this->NumberOfBandBlocks += last - i + 1;
              i = last;
            }
          }
        }

        std::vector<vtkSmartPointer<vtkPolyData>> parts(runs.size());
        ContourRuns contour(this->SDF, g, blocks, runs, this->IsoValue, parts);
        vtkSMPTools::For(0, static_cast<vtkIdType>(runs.size()), 1, contour);
        this->NumberOfEvaluations = contour.Evaluations + this->NumberOfBlocks;
        this->GridBytes = static_cast<vtkIdType>(contour.LargestRun) *
          static_cast<vtkIdType>(sizeof(float)) * vtkSMPTools::GetEstimatedNumberOfThreads();

        std::vector<vtkPolyData*> nonEmpty;
        for (const auto& p : parts)
        {
          if (p)
          {
            nonEmpty.push_back(p);
          }
        }
        surface = Concatenate(nonEmpty).Run();
      }
      else
      {
        // The sampler evaluates the same float points as the sparse path's runs.
        const int ext[6] = { g.WholeExtent[0], g.WholeExtent[1], g.WholeExtent[2], g.WholeExtent[3],
          blocks.First(g, 2, k0), blocks.Last(g, 2, k1 - 1) };
        const double bytes = static_cast<double>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) *
          (ext[5] - ext[4] + 1) * sizeof(float);
        if (!CheckMemory(bytes, this->MemoryLimit, error))
        {
          vtkErrorMacro(<< "cannot mesh densely: " << error);
          failed = true;
          return;
        }
        vtkNew<vtkSDFSampler> sampler;
        sampler->SetSDF(this->SDF);
        sampler->SetUseSDFBounds(s.UseSDFBounds);
        if (!s.UseSDFBounds)
        {
          sampler->SetModelBounds(s.ModelBounds);
        }
        sampler->SetBoundsPadding(s.BoundsPadding);
        sampler->SetSampleDimensions(s.SampleDimensions);
        sampler->SetSpacing(s.Spacing);
        sampler->SetMemoryLimit(this->MemoryLimit);
        sampler->UpdateExtent(ext);
        vtkImageData* image = sampler->GetOutput();
        if (!image->GetPointData()->GetScalars())
        {
          vtkErrorMacro(<< "sampling the grid failed");
          failed = true;
          return;
        }
        this->NumberOfBandBlocks = this->NumberOfBlocks;
        this->NumberOfEvaluations = image->GetNumberOfPoints();
        this->GridBytes = static_cast<vtkIdType>(bytes);
        vtkNew<vtkFlyingEdges3D> contour;
        contour->SetInputData(image);
        contour->SetValue(0, this->IsoValue);
        contour->ComputeNormalsOff();
        contour->ComputeGradientsOff();
        contour->ComputeScalarsOff();
        contour->Update();
        surface = contour->GetOutput();
        Reverse(surface);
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
        PointNormals work{ this->SDF, surface->GetPoints(), normals->GetPointer(0),
          static_cast<float>(std::max(0.1 * g.MinimumSpacing(), 1e-5 * reach)) };
        vtkSMPTools::For(0, surface->GetNumberOfPoints(), work);
        surface->GetPointData()->SetNormals(normals);
      }
    });
  if (failed)
  {
    return 0;
  }
  output->ShallowCopy(surface);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFMesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDF: " << (this->SDF ? this->SDF->GetNodeType() : "(none)") << "\n";
  os << indent << "UseSDFBounds: " << this->UseSDFBounds << "\n";
  os << indent << "ModelBounds: " << this->ModelBounds[0] << ", " << this->ModelBounds[1] << ", "
     << this->ModelBounds[2] << ", " << this->ModelBounds[3] << ", " << this->ModelBounds[4] << ", "
     << this->ModelBounds[5] << "\n";
  os << indent << "BoundsPadding: " << this->BoundsPadding << "\n";
  os << indent << "SampleDimensions: " << this->SampleDimensions[0] << ", "
     << this->SampleDimensions[1] << ", " << this->SampleDimensions[2] << "\n";
  os << indent << "Spacing: " << this->Spacing[0] << ", " << this->Spacing[1] << ", "
     << this->Spacing[2] << "\n";
  os << indent << "IsoValue: " << this->IsoValue << "\n";
  os << indent << "Sparse: " << this->Sparse << "\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "ComputeNormals: " << this->ComputeNormals << "\n";
  os << indent << "MergePoints: " << this->MergePoints << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << " MiB\n";
  os << indent << "NumberOfBlocks: " << this->NumberOfBlocks << "\n";
  os << indent << "NumberOfBandBlocks: " << this->NumberOfBandBlocks << "\n";
  os << indent << "NumberOfEvaluations: " << this->NumberOfEvaluations << "\n";
  os << indent << "GridBytes: " << this->GridBytes << "\n";
}
