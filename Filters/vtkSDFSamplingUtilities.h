// vtkSDFSamplingUtilities.h -- private helpers shared by vtkSDFSampler, vtkSDFMesher and
// vtkSDFMeshAccuracy: the grid a set of sampling settings describes (and the tree it is
// sampled from), the one function that
// maps a grid index to the float point evaluated there (so the dense and the sparse paths
// evaluate bit-identical points), float gradients, memory checks and the threading policy.
// Not installed; not part of the API.
#ifndef vtkSDFSamplingUtilities_h
#define vtkSDFSamplingUtilities_h

#include "vtkFloatArray.h"
#include "vtkSDFNode.h"
#include "vtkSDFPipelineInput.h"
#include "vtkSMPTools.h"
#include "vtkType.h"
#include <vtksys/SystemInformation.hxx>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>

#if defined(__linux__)
#include <cstdio>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>
#endif

namespace sdftrace
{
namespace sampling
{

/** What the user asked for (the properties shared by the sampler and the mesher). */
struct GridSettings
{
  bool UseSDFBounds = true;
  double ModelBounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  double BoundsPadding = 0.05;
  int SampleDimensions[3] = { 64, 64, 64 };
  double Spacing[3] = { 0.0, 0.0, 0.0 };
};

/** The settings of a filter with vtkSDFGridPropertiesMacro() (vtkSDFGridMacros.h). */
template <class Filter>
GridSettings SettingsOf(Filter* self)
{
  GridSettings s;
  s.UseSDFBounds = self->GetUseSDFBounds();
  std::copy(self->GetModelBounds(), self->GetModelBounds() + 6, s.ModelBounds);
  s.BoundsPadding = self->GetBoundsPadding();
  std::copy(self->GetSampleDimensions(), self->GetSampleDimensions() + 3, s.SampleDimensions);
  std::copy(self->GetSpacing(), self->GetSpacing() + 3, s.Spacing);
  return s;
}

/** The grid: point (i, j, k) of WholeExtent lies at Origin + (i, j, k) * Spacing. */
struct Grid
{
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };

  int Dimension(int axis) const
  {
    return this->WholeExtent[2 * axis + 1] - this->WholeExtent[2 * axis] + 1;
  }
  double NumberOfPoints() const
  {
    return static_cast<double>(this->Dimension(0)) * this->Dimension(1) * this->Dimension(2);
  }
  double MinimumSpacing() const
  {
    return std::min({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
  }
  double MaximumSpacing() const
  {
    return std::max({ this->Spacing[0], this->Spacing[1], this->Spacing[2] });
  }
};

/**
 * The float point evaluated at grid index (i, j, k). Computed from the global index in
 * double, then rounded once, so every code path that samples point (i, j, k) -- whole
 * grid, sub-extent, sparse block -- evaluates exactly the same point and gets exactly the
 * same value.
 */
inline glm::vec3 GridPoint(const Grid& g, int i, int j, int k)
{
  return glm::vec3(static_cast<float>(g.Origin[0] + i * g.Spacing[0]),
    static_cast<float>(g.Origin[1] + j * g.Spacing[1]),
    static_cast<float>(g.Origin[2] + k * g.Spacing[2]));
}

/**
 * Gradient of the SDF at p by central differences with step h. The quotient divides by
 * the distance between the float points actually evaluated, not by the nominal 2h, so
 * the rounding of p +- h to float does not bias it (the same reasoning as
 * vtkSDFNode::EvaluateGradient, which is not used here because it calls Update() and is
 * therefore not safe to call from several threads).
 */
inline glm::vec3 Gradient(const vtkSDFNode* sdf, const glm::vec3& p, float h)
{
  glm::vec3 g(0.0f);
  for (int a = 0; a < 3; ++a)
  {
    glm::vec3 lo = p;
    glm::vec3 hi = p;
    lo[a] -= h;
    hi[a] += h;
    const float step = hi[a] - lo[a];
    g[a] = step > 0.0f ? (sdf->Evaluate(hi) - sdf->Evaluate(lo)) / step : 0.0f;
  }
  return g;
}

/** Index ranges of the blocks of edge `size` points, aligned to the whole extent. */
struct BlockLayout
{
  int Size = 8;
  int Count[3] = { 0, 0, 0 };

  BlockLayout(const Grid& g, int size)
    : Size(size)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Count[a] = (g.Dimension(a) + size - 1) / size;
    }
  }
  vtkIdType NumberOfBlocks() const
  {
    return static_cast<vtkIdType>(this->Count[0]) * this->Count[1] * this->Count[2];
  }
};

/**
 * Whether the box of grid points lo..hi (inclusive) provably holds no point where the
 * SDF equals `level` +- `width`: the value at the box's centre differs from `level` by
 * more than lipschitz * half-diagonal + width. A small relative margin covers the
 * rounding of the float evaluation. `centerValue` receives the centre's value.
 */
inline bool BoxIsOutside(const vtkSDFNode* sdf, const Grid& g, const int lo[3], const int hi[3],
  double lipschitz, double level, double width, float& centerValue)
{
  glm::vec3 c;
  double r2 = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    c[a] = static_cast<float>(g.Origin[a] + 0.5 * (lo[a] + hi[a]) * g.Spacing[a]);
    const double half = 0.5 * (hi[a] - lo[a]) * g.Spacing[a];
    r2 += half * half;
  }
  centerValue = sdf->Evaluate(c);
  if (!std::isfinite(centerValue) || !std::isfinite(lipschitz) || !(lipschitz > 0.0))
  {
    return false;
  }
  const double reach = lipschitz * std::sqrt(r2) + width;
  const double gap = std::abs(static_cast<double>(centerValue) - level);
  return gap > reach * (1.0 + 1e-4) + 1e-6 * std::abs(static_cast<double>(centerValue));
}

/** Finite, and strictly positive. */
inline bool IsPositive(double v)
{
  return std::isfinite(v) && v > 0.0;
}

/**
 * Computes the grid from the settings; false with a message on bad settings (missing or
 * unbounded SDF without model bounds, NaN, empty bounds, non-positive dimensions or
 * spacing, more points than an extent can index).
 */
inline bool ComputeGrid(const GridSettings& s, vtkSDFNode* sdf, Grid& grid, std::string& error)
{
  std::ostringstream msg;
  if (!sdf)
  {
    error = "no SDF: call SetSDF() or connect an input that carries one";
    return false;
  }
  std::string why;
  if (!sdf->Validate(why))
  {
    error = "the SDF is incomplete: " + why;
    return false;
  }
  sdf->Update();

  const bool useSpacing = s.Spacing[0] != 0.0 || s.Spacing[1] != 0.0 || s.Spacing[2] != 0.0;
  if (useSpacing)
  {
    for (int a = 0; a < 3; ++a)
    {
      if (!IsPositive(s.Spacing[a]))
      {
        msg << "spacing must be three positive numbers, got (" << s.Spacing[0] << ", "
            << s.Spacing[1] << ", " << s.Spacing[2] << ")";
        error = msg.str();
        return false;
      }
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      if (s.SampleDimensions[a] < 1)
      {
        msg << "sample dimensions must be positive, got (" << s.SampleDimensions[0] << ", "
            << s.SampleDimensions[1] << ", " << s.SampleDimensions[2] << ")";
        error = msg.str();
        return false;
      }
    }
  }

  double b[6];
  if (s.UseSDFBounds)
  {
    if (!sdf->ComputeBounds(b))
    {
      error = "the SDF is unbounded (e.g. a plane): set ModelBounds";
      return false;
    }
    double size = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1]) || b[2 * a] > b[2 * a + 1])
      {
        error = "the SDF's bounds are not finite";
        return false;
      }
      size = std::max(size, b[2 * a + 1] - b[2 * a]);
    }
    if (!(size > 0.0))
    {
      error = "the SDF's bounds are empty";
      return false;
    }
    // Pad so that the grid's outer points lie outside the surface (a contour of the
    // grid is then closed): the relative padding, but at least two voxels.
    for (int a = 0; a < 3; ++a)
    {
      const double extent = b[2 * a + 1] - b[2 * a];
      double pad = s.BoundsPadding > 0.0 ? s.BoundsPadding * size : 0.0;
      if (useSpacing)
      {
        pad = std::max(pad, 2.0 * s.Spacing[a]);
      }
      else if (s.SampleDimensions[a] > 5)
      {
        // h = (extent + 2 pad) / (n - 1) and pad = 2 h give h = extent / (n - 5).
        const double h = std::max(extent, 1e-3 * size) / (s.SampleDimensions[a] - 5);
        pad = std::max(pad, 2.0 * h);
      }
      if (extent <= 0.0)
      {
        pad = std::max(pad, 0.5 * size);
      }
      b[2 * a] -= pad;
      b[2 * a + 1] += pad;
    }
  }
  else
  {
    std::copy(s.ModelBounds, s.ModelBounds + 6, b);
    for (int a = 0; a < 3; ++a)
    {
      if (!std::isfinite(b[2 * a]) || !std::isfinite(b[2 * a + 1]))
      {
        error = "model bounds must be finite numbers";
        return false;
      }
      if (!(b[2 * a] < b[2 * a + 1]))
      {
        msg << "model bounds are empty along "
            << "xyz"[a] << ": [" << b[2 * a] << ", " << b[2 * a + 1] << "]";
        error = msg.str();
        return false;
      }
    }
  }

  for (int a = 0; a < 3; ++a)
  {
    const double extent = b[2 * a + 1] - b[2 * a];
    if (!std::isfinite(extent))
    {
      msg << (s.UseSDFBounds ? "the SDF's bounds are" : "the model bounds (ModelBounds) are")
          << " too large to sample along "
          << "xyz"[a] << ": [" << b[2 * a] << ", " << b[2 * a + 1]
          << "] spans more than the largest number" << (s.UseSDFBounds ? "; set ModelBounds" : "");
      error = msg.str();
      return false;
    }
    double n;
    double h;
    if (useSpacing)
    {
      h = s.Spacing[a];
      // Enough points to cover the bounds; the last point may lie slightly beyond.
      n = std::ceil(extent / h - 1e-9) + 1.0;
    }
    else
    {
      n = s.SampleDimensions[a];
      h = n > 1 ? extent / (n - 1) : extent;
    }
    if (!(n <= static_cast<double>(VTK_INT_MAX) - 1.0) || !IsPositive(h))
    {
      msg << "the grid has too many points along "
          << "xyz"[a] << " (" << n << ")";
      error = msg.str();
      return false;
    }
    grid.WholeExtent[2 * a] = 0;
    grid.WholeExtent[2 * a + 1] = static_cast<int>(n) - 1;
    grid.Origin[a] = b[2 * a];
    grid.Spacing[a] = h;
  }
  return true;
}

/**
 * The tree a filter samples, in.Node (SetSDF()'s own, else the one on inputPort:
 * vtkSDFPipelineInput.h), and its grid g for settings s (for an unbounded tree from the
 * input, s is changed to the region stored with it); a tree from the input is passed on to
 * output. False with error when there is no readable SDF or the grid is bad.
 */
inline bool ResolveGrid(vtkSDFNode* own, vtkInformationVector* inputPort, vtkInformation* outInfo,
  vtkDataObject* output, GridSettings& s, sdftrace::pipeline::InputSDF& in, Grid& g,
  std::string& error)
{
  vtkDataObject* input = sdftrace::pipeline::GetInput(inputPort);
  if (!sdftrace::pipeline::Resolve(own, input, outInfo, in, error))
  {
    return false;
  }
  double unused[6];
  if (in.Node && s.UseSDFBounds && in.HaveRegion && !in.Node->ComputeBounds(unused))
  {
    s.UseSDFBounds = false;
    std::copy(in.Region, in.Region + 6, s.ModelBounds);
  }
  if (!ComputeGrid(s, in.Node, g, error))
  {
    return false;
  }
  sdftrace::pipeline::PassOn(in, input, output);
  return true;
}

/**
 * One RequestData of a grid filter (vtkSDFSampler, vtkSDFMesher): its output (of type
 * Output) emptied, the filter's settings, and the tree it samples with its grid, as
 * ResolveGrid() finds them.
 */
template <class Output>
struct GridRequest
{
  Output* Data = nullptr;
  vtkInformation* OutInfo = nullptr;
  GridSettings Settings;
  sdftrace::pipeline::InputSDF In;
  Grid G;
  std::string Error;

  /** False with Error when the output, the tree or the grid is missing or bad. */
  template <class Filter>
  bool Start(Filter* self, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
  {
    this->OutInfo = outputVector->GetInformationObject(0);
    this->Data = Output::GetData(this->OutInfo);
    if (!this->Data)
    {
      this->Error = "no output data object of the expected type";
      return false;
    }
    this->Data->Initialize();
    this->Settings = SettingsOf(self);
    return ResolveGrid(self->GetSDF(), inputVector[0], this->OutInfo, this->Data, this->Settings,
      this->In, this->G, this->Error);
  }
};

/**
 * Gives `array` (its components set) `tuples` tuples of uninitialized memory that the
 * kernel may back with 2 MiB pages. A big grid written for the first time otherwise takes
 * one page fault per 4 KiB, which on a virtual machine costs about as much as sampling the
 * points. False (array empty) when the memory cannot be had.
 */
inline bool AllocateGridArray(vtkFloatArray* array, vtkIdType tuples)
{
  const vtkIdType values = tuples * array->GetNumberOfComponents();
  const size_t bytes = static_cast<size_t>(values) * sizeof(float);
  const size_t page = size_t(2) << 20;
  if (bytes < 4 * page)
  {
    array->SetNumberOfTuples(tuples);
    return array->GetNumberOfTuples() == tuples;
  }
  const size_t rounded = (bytes + page - 1) / page * page;
  void* memory = nullptr;
  if (posix_memalign(&memory, page, rounded) != 0)
  {
    array->Initialize();
    return false;
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  madvise(memory, rounded, MADV_HUGEPAGE); // a hint: without it, plain pages
#endif
  array->SetArray(static_cast<float*>(memory), values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  return true;
}

/**
 * The memory an allocation may take now, in bytes: the available physical memory, and
 * no more than an address-space limit (ulimit -v, RLIMIT_AS) leaves beyond what the
 * process maps already. `what` names the binding limit. Zero when neither is known.
 */
inline double AvailableMemory(std::string& what)
{
  const double MiB = 1024.0 * 1024.0;
  vtksys::SystemInformation info;
  info.RunMemoryCheck(); // fills the physical memory figures (MiB)
  double available = static_cast<double>(info.GetAvailablePhysicalMemory()) * MiB;
  what = "available physical memory";
#if defined(__linux__)
  struct rlimit limit;
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
  {
    // /proc/self/statm: the first field is the mapped size in pages.
    double mapped = 0.0;
    if (FILE* f = std::fopen("/proc/self/statm", "r"))
    {
      unsigned long pages = 0;
      if (std::fscanf(f, "%lu", &pages) == 1)
      {
        mapped = static_cast<double>(pages) * static_cast<double>(sysconf(_SC_PAGESIZE));
      }
      std::fclose(f);
    }
    const double left = std::max(0.0, static_cast<double>(limit.rlim_cur) - mapped);
    if (!(available > 0.0) || left < available)
    {
      available = left;
      what = "memory left under the address-space limit (ulimit -v)";
    }
  }
#endif
  return available;
}

/** bytes in MiB, e.g. "3.05176e+10 MiB". */
inline std::string FormatMiB(double bytes)
{
  std::ostringstream s;
  s << bytes / (1024.0 * 1024.0) << " MiB";
  return s.str();
}

/**
 * Whether `bytes` may be allocated: at most `limitMiB` (when positive) and at most the
 * memory available (AvailableMemory()). Refusing up front gives a clear error instead of
 * a failed allocation (an exception, or the OOM killer) in the middle of a pipeline.
 * `error` names what needs the memory, e.g. "the grid".
 */
inline bool CheckMemory(
  double bytes, double limitMiB, std::string& error, const std::string& what = "the grid")
{
  const double MiB = 1024.0 * 1024.0;
  std::ostringstream msg;
  if (limitMiB > 0.0 && bytes > limitMiB * MiB)
  {
    msg << what << " needs " << FormatMiB(bytes) << ", more than the memory limit of "
        << FormatMiB(limitMiB * MiB) << " (MemoryLimit)";
    error = msg.str();
    return false;
  }
  std::string limit;
  const double available = AvailableMemory(limit);
  if (available > 0.0 && bytes > available)
  {
    msg << what << " needs " << FormatMiB(bytes) << ", more than the " << FormatMiB(available)
        << " of " << limit;
    error = msg.str();
    return false;
  }
  return true;
}

/**
 * Runs f with the SMP tools' threads. Debian's VTK defaults to the Sequential backend
 * although it is built with STDThread too; the filters here exist to be parallel, so
 * they switch to STDThread for their own loops unless the user chose a backend through
 * VTK_SMP_BACKEND_IN_USE (then that choice is kept) or already selected another one.
 */
template <typename F>
void RunParallel(F&& f)
{
  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const std::string backend = vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "";
  if ((!env || !*env) && backend == "Sequential")
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 0, "STDThread", false }, f);
  }
  else
  {
    f();
  }
}

}
}

#endif
