#include "vtkSDFSampler.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSDFNode.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSDFSamplingUtilities.h"
#include "vtkSDFSphere.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>

vtkStandardNewMacro(vtkSDFSampler);

namespace
{
using namespace sdftrace::sampling;

// Evaluates the blocks of the layout that intersect the output extent; each block is
// either skipped by the narrow-band test (and filled) or evaluated point by point.
struct SampleBlocks
{
  const vtkSDFNode* SDF;
  Grid G;
  BlockLayout Layout;
  int Extent[6];
  int BlockRange[6]; // first and last block index along each axis
  float* Distance;
  float* Gradient; // nullptr without gradients
  bool Band;
  float Width;
  double Lipschitz;
  float Step; // central-difference step of the gradient
  std::atomic<vtkIdType> Skipped{ 0 };

  SampleBlocks(const vtkSDFNode* sdf, const Grid& g, int blockSize, const int extent[6])
    : SDF(sdf)
    , G(g)
    , Layout(g, blockSize)
  {
    std::copy(extent, extent + 6, this->Extent);
    for (int a = 0; a < 3; ++a)
    {
      const int w0 = g.WholeExtent[2 * a];
      this->BlockRange[2 * a] = (extent[2 * a] - w0) / blockSize;
      this->BlockRange[2 * a + 1] = (extent[2 * a + 1] - w0) / blockSize;
    }
  }

  vtkIdType Count(int a) const { return this->BlockRange[2 * a + 1] - this->BlockRange[2 * a] + 1; }

  vtkIdType Index(int i, int j, int k) const
  {
    const vtkIdType nx = this->Extent[1] - this->Extent[0] + 1;
    const vtkIdType ny = this->Extent[3] - this->Extent[2] + 1;
    return ((k - this->Extent[4]) * ny + (j - this->Extent[2])) * nx + (i - this->Extent[0]);
  }

  // values[n] for the n-th point of the box [clo, chi] (x fastest): the points go through
  // the tree in structure-of-arrays batches, one virtual call per node per batch and the
  // nodes' loops vectorised over the lanes.
  void EvaluateBlock(const int clo[3], const int chi[3], std::vector<float>& values) const
  {
    values.resize(
      static_cast<size_t>(chi[0] - clo[0] + 1) * (chi[1] - clo[1] + 1) * (chi[2] - clo[2] + 1));
    vtkSDFPointBatch batch;
    int lanes = 0;
    size_t done = 0;
    for (int k = clo[2]; k <= chi[2]; ++k)
    {
      for (int j = clo[1]; j <= chi[1]; ++j)
      {
        for (int i = clo[0]; i <= chi[0]; ++i)
        {
          batch.Set(lanes++, GridPoint(this->G, i, j, k));
          if (lanes == vtkSDFPointBatch::Capacity)
          {
            this->SDF->EvaluateLanes(batch, values.data() + done, lanes);
            done += static_cast<size_t>(lanes);
            lanes = 0;
          }
        }
      }
    }
    if (lanes > 0)
    {
      this->SDF->EvaluateLanes(batch, values.data() + done, lanes);
    }
  }

  void operator()(vtkIdType first, vtkIdType last)
  {
    const vtkIdType nbx = this->Count(0);
    const vtkIdType nby = this->Count(1);
    const int B = this->Layout.Size;
    std::vector<float> values;
    for (vtkIdType b = first; b < last; ++b)
    {
      const int bijk[3] = { static_cast<int>(b % nbx) + this->BlockRange[0],
        static_cast<int>((b / nbx) % nby) + this->BlockRange[2],
        static_cast<int>(b / (nbx * nby)) + this->BlockRange[4] };
      // The block's own points (whole-extent aligned), and their part in the extent.
      int lo[3], hi[3], clo[3], chi[3];
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = this->G.WholeExtent[2 * a] + bijk[a] * B;
        hi[a] = std::min(lo[a] + B - 1, this->G.WholeExtent[2 * a + 1]);
        clo[a] = std::max(lo[a], this->Extent[2 * a]);
        chi[a] = std::min(hi[a], this->Extent[2 * a + 1]);
      }
      float centre = 0.0f;
      if (this->Band &&
        BoxIsOutside(this->SDF, this->G, lo, hi, this->Lipschitz, 0.0, this->Width, centre))
      {
        const float fill = centre > 0.0f ? this->Width : -this->Width;
        for (int k = clo[2]; k <= chi[2]; ++k)
        {
          for (int j = clo[1]; j <= chi[1]; ++j)
          {
            const vtkIdType row = this->Index(clo[0], j, k);
            std::fill(this->Distance + row, this->Distance + row + (chi[0] - clo[0] + 1), fill);
            if (this->Gradient)
            {
              std::fill(
                this->Gradient + 3 * row, this->Gradient + 3 * (row + (chi[0] - clo[0] + 1)), 0.0f);
            }
          }
        }
        ++this->Skipped;
        continue;
      }
      this->EvaluateBlock(clo, chi, values);
      size_t at = 0;
      for (int k = clo[2]; k <= chi[2]; ++k)
      {
        for (int j = clo[1]; j <= chi[1]; ++j)
        {
          vtkIdType id = this->Index(clo[0], j, k);
          for (int i = clo[0]; i <= chi[0]; ++i, ++id, ++at)
          {
            const glm::vec3 p = GridPoint(this->G, i, j, k);
            float v = values[at];
            const bool clamped = this->Band && std::abs(v) >= this->Width;
            if (this->Band)
            {
              v = std::max(-this->Width, std::min(this->Width, v));
            }
            this->Distance[id] = v;
            if (this->Gradient)
            {
              const glm::vec3 g =
                clamped ? glm::vec3(0.0f) : sdftrace::sampling::Gradient(this->SDF, p, this->Step);
              this->Gradient[3 * id] = g.x;
              this->Gradient[3 * id + 1] = g.y;
              this->Gradient[3 * id + 2] = g.z;
            }
          }
        }
      }
    }
  }
};
}

//------------------------------------------------------------------------------
vtkSDFSampler::vtkSDFSampler()
{
  this->SetNumberOfInputPorts(1);
}

//------------------------------------------------------------------------------
vtkSDFSampler::~vtkSDFSampler()
{
  this->SetSDF(nullptr);
}

//------------------------------------------------------------------------------
vtkSDFGridPropertiesImplementationMacro(vtkSDFSampler);

//------------------------------------------------------------------------------
const char* vtkSDFSampler::GetSMPBackend()
{
  const char* name = nullptr;
  RunParallel([&]() { name = vtkSMPTools::GetBackend(); });
  return name;
}

//------------------------------------------------------------------------------
int vtkSDFSampler::GetSMPNumberOfThreads()
{
  int n = 1;
  RunParallel([&]() { n = vtkSMPTools::GetEstimatedNumberOfThreads(); });
  return n;
}

//------------------------------------------------------------------------------
bool vtkSDFSampler::ComputeGrid(int wholeExtent[6], double origin[3], double spacing[3])
{
  Grid g;
  std::string error;
  if (!sdftrace::sampling::ComputeGrid(SettingsOf(this), this->SDF, g, error))
  {
    vtkErrorMacro(<< error);
    return false;
  }
  std::copy(g.WholeExtent, g.WholeExtent + 6, wholeExtent);
  std::copy(g.Origin, g.Origin + 3, origin);
  std::copy(g.Spacing, g.Spacing + 3, spacing);
  return true;
}

//------------------------------------------------------------------------------
int vtkSDFSampler::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  GridSettings settings = SettingsOf(this);
  vtkSmartPointer<vtkSDFNode> sdf = this->SDF;
  if (!sdf && this->GetNumberOfInputConnections(0) > 0)
  {
    // The tree arrives with the input's data, after this pass, so the extent must not
    // depend on it: SampleDimensions give it, or ModelBounds with a Spacing. With
    // UseSDFBounds, origin and spacing are provisional here and set in RequestData (as
    // vtkResampleToImage does).
    const bool useSpacing =
      settings.Spacing[0] != 0.0 || settings.Spacing[1] != 0.0 || settings.Spacing[2] != 0.0;
    if (useSpacing && settings.UseSDFBounds)
    {
      vtkErrorMacro(<< "with the SDF from the input, a Spacing needs ModelBounds "
                       "(or use SampleDimensions)");
      return 0;
    }
    sdf = vtkSmartPointer<vtkSDFSphere>::New(); // stands in: the grid does not depend on it
  }
  Grid g;
  std::string error;
  if (!sdftrace::sampling::ComputeGrid(settings, sdf, g, error))
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), g.WholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), g.Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), g.Spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFSampler::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->NumberOfBlocks = 0;
  this->NumberOfSkippedBlocks = 0;
  GridRequest<vtkImageData> r;
  if (!r.Start(this, inputVector, outputVector))
  {
    vtkErrorMacro(<< r.Error);
    return 0;
  }
  vtkImageData* output = r.Data;
  vtkInformation* outInfo = r.OutInfo;
  const Grid& g = r.G;
  sdftrace::pipeline::InputSDF& in = r.In;
  vtkSmartPointer<vtkSDFNode> sdf = in.Node;

  // Only the requested piece; an unset request means the whole grid.
  int ext[6];
  std::copy(g.WholeExtent, g.WholeExtent + 6, ext);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), ext);
  }
  for (int a = 0; a < 3; ++a)
  {
    ext[2 * a] = std::max(ext[2 * a], g.WholeExtent[2 * a]);
    ext[2 * a + 1] = std::min(ext[2 * a + 1], g.WholeExtent[2 * a + 1]);
  }
  output->SetOrigin(g.Origin);
  output->SetSpacing(g.Spacing);
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return 1; // an empty request gives an empty image
  }

  const double points =
    static_cast<double>(ext[1] - ext[0] + 1) * (ext[3] - ext[2] + 1) * (ext[5] - ext[4] + 1);
  const double bytes = points * sizeof(float) * (this->ComputeGradients ? 4.0 : 1.0);
  if (!CheckMemory(bytes, this->MemoryLimit, r.Error))
  {
    vtkErrorMacro(<< "cannot sample " << (ext[1] - ext[0] + 1) << " x " << (ext[3] - ext[2] + 1)
                  << " x " << (ext[5] - ext[4] + 1)
                  << " points (SampleDimensions, Spacing): " << r.Error);
    return 0;
  }

  vtkNew<vtkFloatArray> distance;
  distance->SetName("Distance");
  vtkNew<vtkFloatArray> gradient;
  gradient->SetName("Gradient");
  gradient->SetNumberOfComponents(3);
  try
  {
    sdftrace::sampling::AllocateGridArray(distance, static_cast<vtkIdType>(points));
    if (this->ComputeGradients)
    {
      sdftrace::sampling::AllocateGridArray(gradient, static_cast<vtkIdType>(points));
    }
  }
  catch (const std::bad_alloc&)
  {
    distance->Initialize();
  }
  // vtkDataArray reports a failed allocation and leaves the array empty.
  if (distance->GetNumberOfTuples() != static_cast<vtkIdType>(points) ||
    (this->ComputeGradients && gradient->GetNumberOfTuples() != static_cast<vtkIdType>(points)))
  {
    vtkErrorMacro(<< "out of memory allocating " << bytes / (1024.0 * 1024.0) << " MiB");
    return 0;
  }

  // Update() packs the parameters; Evaluate() is then thread-safe.
  sdf->Update();
  SampleBlocks work(sdf.Get(), g, this->BlockSize, ext);
  work.Distance = distance->GetPointer(0);
  work.Gradient = this->ComputeGradients ? gradient->GetPointer(0) : nullptr;
  work.Band = this->NarrowBand;
  work.Width =
    static_cast<float>(this->BandWidth > 0.0 ? this->BandWidth : 3.0 * g.MaximumSpacing());
  work.Lipschitz = sdf->GetLipschitz();
  // A tenth of a voxel, but not below what float coordinates of this size resolve.
  double reach = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    reach = std::max({ reach, std::abs(g.Origin[a]),
      std::abs(g.Origin[a] + g.WholeExtent[2 * a + 1] * g.Spacing[a]) });
  }
  work.Step = static_cast<float>(std::max(0.1 * g.MinimumSpacing(), 1e-5 * reach));

  const vtkIdType blocks = work.Count(0) * work.Count(1) * work.Count(2);
  RunParallel([&]() { vtkSMPTools::For(0, blocks, 1, work); });
  this->NumberOfBlocks = blocks;
  this->NumberOfSkippedBlocks = work.Skipped;

  output->SetExtent(ext);
  output->GetPointData()->SetScalars(distance);
  if (this->ComputeGradients)
  {
    output->GetPointData()->SetVectors(gradient);
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFSampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  this->PrintGridProperties(os, indent);
  os << indent << "ComputeGradients: " << this->ComputeGradients << "\n";
  os << indent << "NarrowBand: " << this->NarrowBand << " (BandWidth " << this->BandWidth << ")\n";
  os << indent << "BlockSize: " << this->BlockSize << "\n";
  os << indent << "NumberOfBlocks: " << this->NumberOfBlocks << " (skipped "
     << this->NumberOfSkippedBlocks << ")\n";
}
