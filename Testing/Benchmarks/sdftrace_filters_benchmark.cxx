// sdftrace_filters_benchmark -- sampling and meshing speed and memory of SDFTrace::Filters.
//
//   sdftrace_filters_benchmark [--machine "NAME"] [--sample 256] [--mesh 256,512]
//                              [--time T] [--repeat N] [--no-vtk]
//
// On the embedded default scene's SDF at time T (default 0), over its padded bounds:
// - sampling N^3 points: vtkSampleFunction (float output, normals off: the VTK way,
//   one virtual EvaluateFunction(double*) per point) on the global vtkSMPTools backend
//   (Debian's default: Sequential) and on the threads the SDFTrace filters use, against
//   vtkSDFSampler (vtkSMPTools, float Evaluate), dense and narrow band (3 voxels); and
//   VTK's own functions (vtkSphere, vtkImplicitBoolean of 8 vtkSpheres) through
//   vtkSampleFunction against the same SDFs as nodes through vtkSDFSampler;
// - meshing at each size: dense (vtkSDFSampler + vtkFlyingEdges3D) against the sparse
//   vtkSDFMesher (narrow-band blocks only; with normals and point merging off as flying
//   edges, and with the class defaults), and at the sampling size also
//   vtkSampleFunction + vtkFlyingEdges3D.
// Every measurement runs in a child process of its own (fork), so its peak memory is its
// own: "peak MiB" is the growth of the resident set, getrusage's ru_maxrss at the end less
// the resident size at the start of the child. "buffer MiB" is the largest grid buffer the
// method holds (the sampled image; for the sparse mesher, its runs' images). Times are
// wall-clock and CPU (user + system, all threads), the best of --repeat runs. Prints a
// Markdown table.
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkImplicitBoolean.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFMesher.h"
#include "vtkSDFNode.h"
#include "vtkSDFSampler.h"
#include "vtkSDFScene.h"
#include "vtkSDFSphere.h"
#include "vtkSMPTools.h"
#include "vtkSampleFunction.h"
#include "vtkSmartPointer.h"
#include "vtkSphere.h"

#ifdef SDFTRACE_HAVE_OPENVDB
#include "vtkSDFOpenVDBWriter.h"
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

namespace
{
struct Result
{
  bool Ok = false;
  double Ms = 0.0;
  double CpuMs = 0.0;
  double PeakMiB = 0.0;
  double BufferMiB = 0.0;
  long long Triangles = -1;
  long long Evaluations = 0;
};

double Now()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// A sampler or mesher of sdf on the n^3 grid over box b.
template <class Filter>
vtkSmartPointer<Filter> OnGrid(vtkSDFNode* sdf, const double b[6], int n)
{
  auto filter = vtkSmartPointer<Filter>::New();
  filter->SetSDF(sdf);
  filter->SetModelBounds(b);
  filter->SetSampleDimensions(n, n, n);
  return filter;
}

// CPU time of the calling thread in ms: per-point costs that a shared machine's load
// does not inflate.
double ThreadCpuMs()
{
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// One timed run of a grid filter over n^3 points of the region bounds(n, b) gives: made
// by OnGrid, set up by configure, updated, then finish fills the rest of the result.
template <class Filter, class Bounds, class Configure, class Finish>
Result TimedOnGrid(vtkSDFNode* node, int n, Bounds bounds, Configure configure, Finish finish)
{
  Result r;
  double b[6];
  bounds(n, b);
  const double t0 = Now();
  vtkSmartPointer<Filter> filter = OnGrid<Filter>(node, b, n);
  configure(filter.Get());
  filter->Update();
  r.Ms = Now() - t0;
  finish(filter.Get(), r);
  return r;
}

double ResidentMiB()
{
  long pages = 0, resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f)
  {
    if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2)
    {
      resident = 0;
    }
    std::fclose(f);
  }
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

// Runs job in a child process and returns what it measured, with its peak memory.
template <class Job>
Result InChild(Job job)
{
  int fd[2];
  if (pipe(fd) != 0)
  {
    return Result{};
  }
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fd[0]);
    const double start = ResidentMiB();
    rusage before;
    getrusage(RUSAGE_SELF, &before);
    Result r = job();
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    r.PeakMiB = usage.ru_maxrss / 1024.0 - start; // ru_maxrss is in KiB on Linux
    auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
    r.CpuMs = ms(usage.ru_utime) + ms(usage.ru_stime) - ms(before.ru_utime) - ms(before.ru_stime);
    const ssize_t written = write(fd[1], &r, sizeof(r));
    _exit(written == static_cast<ssize_t>(sizeof(r)) ? 0 : 1);
  }
  close(fd[1]);
  Result r;
  if (pid < 0 || read(fd[0], &r, sizeof(r)) != static_cast<ssize_t>(sizeof(r)))
  {
    r = Result{};
  }
  close(fd[0]);
  int status;
  if (pid > 0)
  {
    waitpid(pid, &status, 0);
  }
  return r;
}

template <class Job>
Result Best(int repeat, Job job)
{
  Result best;
  for (int i = 0; i < repeat; ++i)
  {
    Result r = InChild(job);
    if (r.Ok && (!best.Ok || r.Ms < best.Ms))
    {
      best = r;
    }
  }
  return best;
}

std::vector<int> ParseList(const char* s)
{
  std::vector<int> v;
  std::stringstream list(s);
  std::string item;
  while (std::getline(list, item, ','))
  {
    const int n = std::atoi(item.c_str());
    if (n >= 8)
    {
      v.push_back(n);
    }
  }
  return v;
}

const double MiB = 1024.0 * 1024.0;
// VTK's own implicit functions against the same SDFs as nodes, sampled on the same
// grid with the same threads: a sphere (vtkSphere / vtkSDFSphere) and a union of eight
// spheres (vtkImplicitBoolean / vtkSDFBoolean).
template <class VTKJob, class OurJob, class Row>
void VTKOwnFunctionRows(int repeat, int n, VTKJob vtkSampleOf, OurJob ourSampleOf, Row row)
{
  vtkNew<vtkSphere> sphere;
  sphere->SetRadius(3.0);
  vtkNew<vtkSDFSphere> sdfSphere;
  sdfSphere->SetRadius(3.0);
  vtkNew<vtkImplicitBoolean> vtkUnion;
  vtkUnion->SetOperationTypeToUnion();
  vtkNew<vtkSDFBoolean> sdfUnion;
  sdfUnion->SetOperationToUnion();
  for (int k = 0; k < 8; ++k)
  {
    const double c[3] = { 4.0 * (k & 1) - 2.0, 8.0 * ((k >> 1) & 1) - 4.0, 4.0 * (k >> 2) - 2.0 };
    vtkNew<vtkSphere> s;
    s->SetCenter(c[0], c[1], c[2]);
    s->SetRadius(1.5);
    vtkUnion->AddFunction(s);
    vtkNew<vtkSDFSphere> t;
    t->SetCenter(c[0], c[1], c[2]);
    t->SetRadius(1.5);
    sdfUnion->AddChild(t);
  }
  const Result vtkOne = Best(repeat, vtkSampleOf(sphere, n, false, true));
  row("sampling", n, "vtkSampleFunction of vtkSphere, the filters' threads", vtkOne, Result());
  row("sampling", n, "vtkSDFSampler of vtkSDFSphere",
    Best(repeat, ourSampleOf(sdfSphere, n, false)), vtkOne);
  const Result vtkEight = Best(repeat, vtkSampleOf(vtkUnion, n, false, true));
  row("sampling", n, "vtkSampleFunction of vtkImplicitBoolean (8 vtkSpheres), the filters' threads",
    vtkEight, Result());
  row("sampling", n, "vtkSDFSampler of vtkSDFBoolean (8 vtkSDFSpheres)",
    Best(repeat, ourSampleOf(sdfUnion, n, false)), vtkEight);
}

}

int main(int argc, char** argv)
{
  std::string machine;
  int sampleSize = 256;
  std::vector<int> meshSizes = { 256, 512 };
  double time = 0.0;
  int repeat = 1;
  bool withVTK = true;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    if (a == "--machine" && value)
    {
      machine = argv[++i];
    }
    else if (a == "--sample" && value)
    {
      sampleSize = std::atoi(argv[++i]);
    }
    else if (a == "--mesh" && value)
    {
      meshSizes = ParseList(argv[++i]);
    }
    else if (a == "--time" && value)
    {
      time = std::atof(argv[++i]);
    }
    else if (a == "--repeat" && value)
    {
      repeat = std::max(1, std::atoi(argv[++i]));
    }
    else if (a == "--no-vtk")
    {
      withVTK = false;
    }
    else
    {
      std::fprintf(stderr,
        "usage: sdftrace_filters_benchmark [--machine NAME] [--sample 256] [--mesh 256,512]\n"
        "                                  [--time T] [--repeat N] [--no-vtk]\n");
      return 2;
    }
  }
  if (sampleSize < 8)
  {
    std::fprintf(stderr, "sdftrace_filters_benchmark: --sample needs a size of at least 8\n");
    return 2;
  }
  if (machine.empty())
  {
    char host[256] = "unknown";
    gethostname(host, sizeof(host) - 1);
    machine = std::string(host) + ", " + std::to_string(sysconf(_SC_NPROCESSORS_ONLN)) + " cores";
  }

  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  scene->SetTime(time);
  vtkSDFNode* sdf = scene->GetSDF();
  sdf->Update();

  // One region for every method: the grid vtkSDFSampler derives from the SDF's bounds.
  auto bounds = [&](int n, double b[6])
  {
    vtkNew<vtkSDFSampler> s;
    s->SetSDF(sdf);
    s->SetSampleDimensions(n, n, n);
    int ext[6];
    double origin[3], spacing[3];
    s->ComputeGrid(ext, origin, spacing);
    for (int a = 0; a < 3; ++a)
    {
      b[2 * a] = origin[a];
      b[2 * a + 1] = origin[a] + ext[2 * a + 1] * spacing[a];
    }
  };

  // vtkSampleFunction (+ vtkFlyingEdges3D) of f; with sameThreads on the threads the
  // SDFTrace filters use (both are vtkSMPTools algorithms), else on the global backend.
  auto vtkSampleOf = [&](vtkImplicitFunction* f, int n, bool contour, bool sameThreads)
  {
    return [&, f, n, contour, sameThreads]()
    {
      Result r;
      double b[6];
      bounds(n, b);
      const double t0 = Now();
      vtkNew<vtkSampleFunction> sample;
      sample->SetImplicitFunction(f);
      sample->SetModelBounds(b);
      sample->SetSampleDimensions(n, n, n);
      sample->SetOutputScalarTypeToFloat();
      sample->ComputeNormalsOff();
      vtkNew<vtkFlyingEdges3D> fe;
      fe->SetInputConnection(sample->GetOutputPort());
      fe->SetValue(0, 0.0);
      fe->ComputeNormalsOff();
      vtkAlgorithm* last = contour ? static_cast<vtkAlgorithm*>(fe) : sample;
      if (sameThreads)
      {
        vtkSMPTools::LocalScope(vtkSMPTools::Config{ 0, vtkSDFSampler::GetSMPBackend(), false },
          [&]() { last->Update(); });
      }
      else
      {
        last->Update();
      }
      r.Triangles = contour ? fe->GetOutput()->GetNumberOfPolys() : -1;
      r.Ms = Now() - t0;
      r.BufferMiB = sample->GetOutput()->GetNumberOfPoints() * 4.0 / MiB;
      r.Evaluations = sample->GetOutput()->GetNumberOfPoints();
      r.Ok = true;
      return r;
    };
  };
  auto vtkSample = [&](int n, bool contour) { return vtkSampleOf(sdf, n, contour, false); };

  auto ourSampleOf = [&](vtkSDFNode* node, int n, bool band)
  {
    return [&, node, n, band]()
    {
      return TimedOnGrid<vtkSDFSampler>(
        node, n, bounds, [&](vtkSDFSampler* sampler) { sampler->SetNarrowBand(band); },
        [](vtkSDFSampler* sampler, Result& r)
        {
          r.BufferMiB = sampler->GetOutput()->GetNumberOfPoints() * 4.0 / MiB;
          const double perBlock = std::pow(sampler->GetBlockSize(), 3);
          r.Evaluations = static_cast<long long>(
            (sampler->GetNumberOfBlocks() - sampler->GetNumberOfSkippedBlocks()) * perBlock +
            sampler->GetNumberOfSkippedBlocks());
          r.Ok = sampler->GetOutput()->GetNumberOfPoints() > 0;
        });
    };
  };
  auto ourSample = [&](int n, bool band) { return ourSampleOf(sdf, n, band); };

  // With asFlyingEdges, normals and point merging off, as vtkFlyingEdges3D above (which
  // computes no normals and whose points are unique by construction); else the class
  // defaults (normals on, the sparse seams' duplicate points merged).
  auto ourMesh = [&](int n, bool sparse, bool asFlyingEdges = true)
  {
    return [&, n, sparse, asFlyingEdges]()
    {
      return TimedOnGrid<vtkSDFMesher>(
        sdf, n, bounds,
        [&](vtkSDFMesher* mesher)
        {
          mesher->SetSparse(sparse);
          if (asFlyingEdges)
          {
            mesher->ComputeNormalsOff();
            mesher->MergePointsOff();
          }
        },
        [](vtkSDFMesher* mesher, Result& r)
        {
          r.Triangles = mesher->GetOutput()->GetNumberOfPolys();
          r.BufferMiB = mesher->GetGridBytes() / MiB;
          r.Evaluations = mesher->GetNumberOfEvaluations();
          r.Ok = r.Triangles > 0;
        });
    };
  };

  auto ourDenseFE = [&](int n)
  {
    return [&, n]()
    {
      Result r;
      double b[6];
      bounds(n, b);
      const double t0 = Now();
      vtkSmartPointer<vtkSDFSampler> sampler = OnGrid<vtkSDFSampler>(sdf, b, n);
      vtkNew<vtkFlyingEdges3D> fe;
      fe->SetInputConnection(sampler->GetOutputPort());
      fe->SetValue(0, 0.0);
      fe->ComputeNormalsOff();
      // vtkFlyingEdges3D is threaded with vtkSMPTools too: give it the same threads.
      vtkSMPTools::LocalScope(
        vtkSMPTools::Config{ 0, vtkSDFSampler::GetSMPBackend(), false }, [&]() { fe->Update(); });
      r.Ms = Now() - t0;
      r.Triangles = fe->GetOutput()->GetNumberOfPolys();
      r.BufferMiB = sampler->GetOutput()->GetNumberOfPoints() * 4.0 / MiB;
      r.Evaluations = sampler->GetOutput()->GetNumberOfPoints();
      r.Ok = r.Triangles > 0;
      return r;
    };
  };

  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  std::printf("Machine: %s\n", machine.c_str());
  std::printf("vtkSMPTools: global backend %s (VTK_SMP_BACKEND_IN_USE=%s); SDFTrace filters run "
              "on %s with %d threads\n",
    vtkSMPTools::GetBackend(), env ? env : "(unset)", vtkSDFSampler::GetSMPBackend(),
    vtkSDFSampler::GetSMPNumberOfThreads());
  std::printf("SDF: the default scene at t = %g (Lipschitz %.3f)\n\n", time, sdf->GetLipschitz());
  // A row; base is the row this one is compared with (none: it is a base row itself).
  auto row = [](const char* task, int n, const char* method, const Result& r, const Result& base)
  {
    if (!r.Ok)
    {
      std::printf("| %s | %d^3 | %s | failed | | | | | | | |\n", task, n, method);
      return;
    }
    char speed[32] = "1.0x (base)";
    char cpuSpeed[32] = "1.0x (base)";
    if (base.Ok)
    {
      std::snprintf(speed, sizeof(speed), "%.1fx", base.Ms / r.Ms);
      std::snprintf(cpuSpeed, sizeof(cpuSpeed), "%.1fx", base.CpuMs / r.CpuMs);
    }
    char tris[32] = "-";
    if (r.Triangles >= 0)
    {
      std::snprintf(tris, sizeof(tris), "%lld", r.Triangles);
    }
    std::printf("| %s | %d^3 | %s | %.0f | %s | %.0f | %s | %.0f | %.1f | %lld | %s |\n", task, n,
      method, r.Ms, speed, r.CpuMs, cpuSpeed, r.PeakMiB, r.BufferMiB, r.Evaluations, tris);
    std::fflush(stdout);
  };

  // Evaluation alone, one thread, random points in the scene's box: what every filter's
  // inner loop costs per point.
  double evaluateNs = 0.0;
  {
    double b[6];
    bounds(64, b);
    std::vector<glm::vec3> points(1 << 20);
    unsigned seed = 12345;
    auto uniform = [&seed](double lo, double hi)
    {
      seed = seed * 1664525u + 1013904223u;
      return lo + (hi - lo) * (seed >> 8) / 16777216.0;
    };
    for (glm::vec3& p : points)
    {
      p = glm::vec3(uniform(b[0], b[1]), uniform(b[2], b[3]), uniform(b[4], b[5]));
    }
    std::vector<float> values(points.size());
    double sum = 0.0;
    auto perPoint = [&](auto&& evaluate)
    {
      const double t0 = ThreadCpuMs();
      evaluate();
      sum += values[points.size() / 2];
      return 1e6 * (ThreadCpuMs() - t0) / static_cast<double>(points.size());
    };
    const double virtualNs = perPoint(
      [&]()
      {
        for (size_t i = 0; i < points.size(); ++i)
        {
          double x[3] = { points[i].x, points[i].y, points[i].z };
          values[i] = static_cast<float>(sdf->FunctionValue(x));
        }
      });
    const double scalarNs = perPoint(
      [&]()
      {
        for (size_t i = 0; i < points.size(); ++i)
        {
          values[i] = sdf->Evaluate(points[i]);
        }
      });
    const double batchNs =
      perPoint([&]() { sdf->EvaluateMany(points.data(), values.data(), points.size()); });
    // The lanes themselves: the points already in structure-of-arrays batches, as the
    // filters fill them.
    const int lanes = vtkSDFNode::MaximumBatchSize;
    std::vector<vtkSDFPointBatch> batches((points.size() + lanes - 1) / lanes);
    for (size_t i = 0; i < points.size(); ++i)
    {
      batches[i / lanes].Set(static_cast<int>(i % lanes), points[i]);
    }
    const double lanesNs = perPoint(
      [&]()
      {
        for (size_t b = 0; b < batches.size(); ++b)
        {
          const int m = static_cast<int>(std::min<size_t>(lanes, points.size() - b * lanes));
          sdf->EvaluateLanes(batches[b], values.data() + b * lanes, m);
        }
      });
    evaluateNs = scalarNs;
    const char* lanesEnv = std::getenv("SDFTRACE_LANES");
    const bool base = lanesEnv && std::string(lanesEnv) == "base";
    std::printf("Evaluation of the SDF, one thread, ns of CPU per point: vtkImplicitFunction::"
                "FunctionValue %.1f, Evaluate %.1f, EvaluateMany (points one after the other, "
                "batches of %d) %.1f, EvaluateLanes (structure-of-arrays batches) %.1f; "
                "Evaluate / EvaluateLanes %.1fx; lanes: %s (checksum %g)\n\n",
      virtualNs, scalarNs, lanes, batchNs, lanesNs, scalarNs / lanesNs,
      base ? "base (SDFTRACE_LANES=base)" : "AVX2 where the processor has it", sum);
  }

  std::printf("| task | grid | method | wall ms | speed-up | CPU ms | CPU speed-up | peak MiB | "
              "buffer MiB | evaluations | triangles |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");

  // Sampling.
  Result base;
  if (withVTK)
  {
    base = Best(repeat, vtkSample(sampleSize, false));
    row("sampling", sampleSize, "vtkSampleFunction (float, no normals)", base, Result());
  }
  // What a VTK user pays per point handing the tree to vtkSampleFunction, by CPU time (its
  // threads included), against one thread's Evaluate on random points above.
  const auto vtkPerPoint = [&](const Result& r)
  { return r.Ok && r.Evaluations > 0 ? 1e6 * r.CpuMs / static_cast<double>(r.Evaluations) : 0.0; };
  Result sameThreads;
  if (withVTK)
  {
    sameThreads = Best(repeat, vtkSampleOf(sdf, sampleSize, false, true));
    row("sampling", sampleSize, "vtkSampleFunction, the filters' threads", sameThreads, base);
  }
  const Result dense = Best(repeat, ourSample(sampleSize, false));
  row("sampling", sampleSize, "vtkSDFSampler", dense, sameThreads.Ok ? sameThreads : base);
  const Result band = Best(repeat, ourSample(sampleSize, true));
  row("sampling", sampleSize, "vtkSDFSampler, narrow band 3 voxels", band,
    sameThreads.Ok ? sameThreads : base);
  if (withVTK)
  {
    VTKOwnFunctionRows(repeat, sampleSize, vtkSampleOf, ourSampleOf, row);
  }

  // Meshing.
  for (int n : meshSizes)
  {
    Result vtkMesh;
    if (withVTK && n == sampleSize)
    {
      vtkMesh = Best(repeat, vtkSample(n, true));
      row("meshing", n, "vtkSampleFunction + vtkFlyingEdges3D", vtkMesh, Result());
    }
    const Result denseMesh = Best(repeat, ourDenseFE(n));
    row("meshing", n, "vtkSDFSampler + vtkFlyingEdges3D (dense)", denseMesh, Result());
    const Result sparseMesh = Best(repeat, ourMesh(n, true));
    row("meshing", n, "vtkSDFMesher sparse, normals and merging off", sparseMesh, denseMesh);
    const Result defaultMesh = Best(repeat, ourMesh(n, true, false));
    row("meshing", n, "vtkSDFMesher sparse, class defaults", defaultMesh, denseMesh);
    if (vtkMesh.Ok && sparseMesh.Ok)
    {
      std::printf(
        "|  |  | (sparse vs vtkSampleFunction + vtkFlyingEdges3D: %.1fx) | | | | | | | | |\n",
        vtkMesh.Ms / sparseMesh.Ms);
    }
  }
#ifdef SDFTRACE_HAVE_OPENVDB
  // The level set of a sphere of radius 1 at voxel size 2/256, half width 3: OpenVDB's own
  // createLevelSetSphere against vtkSDFOpenVDBWriter's build (the grid without the file).
  // Each child runs its method once untimed first, so that neither pays for starting
  // TBB's threads and OpenVDB's allocators.
  {
    openvdb::initialize();
    const float h = 2.0f / 256.0f;
    const float halfWidth = 3.0f;
    auto reference = [&]()
    {
      Result r;
      openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        1.0f, openvdb::Vec3f(0.0f), h, halfWidth);
      const double t0 = Now();
      openvdb::FloatGrid::Ptr grid = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(
        1.0f, openvdb::Vec3f(0.0f), h, halfWidth);
      r.Ms = Now() - t0;
      r.Evaluations = static_cast<long long>(grid->activeVoxelCount());
      r.BufferMiB = grid->memUsage() / MiB;
      r.Ok = true;
      return r;
    };
    auto ours = [&]()
    {
      Result r;
      vtkNew<vtkSDFSphere> sphere;
      sphere->SetRadius(1.0);
      vtkNew<vtkSDFOpenVDBWriter> writer;
      writer->SetSDF(sphere);
      writer->SetVoxelSize(h);
      writer->SetHalfWidth(halfWidth);
      const std::string path = "/tmp/sdftrace_benchmark_" + std::to_string(getpid()) + ".vdb";
      writer->SetFileName(path.c_str());
      r.Ok = writer->Write() == 1 && writer->Write() == 1;
      std::remove(path.c_str());
      r.Ms = 1e3 * writer->GetBuildTime();
      r.Evaluations = static_cast<long long>(writer->GetActiveVoxelCount());
      return r;
    };
    const Result ref = Best(repeat, reference);
    row("level set", 256, "openvdb::tools::createLevelSetSphere", ref, Result());
    const Result built = Best(repeat, ours);
    if (built.Ok && ref.Ok)
    {
      std::printf(
        "| level set | 256^3 | vtkSDFOpenVDBWriter (build) | %.0f | %.2fx the time | %.0f "
        "| %.2fx the time | %.0f | | %lld | |\n",
        built.Ms, built.Ms / ref.Ms, built.CpuMs, built.CpuMs / ref.CpuMs, built.PeakMiB,
        built.Evaluations);
      std::printf("|  |  | (active voxels: %s) | | | | | | | | |\n",
        built.Evaluations == ref.Evaluations ? "identical counts" : "COUNTS DIFFER");
    }
    else
    {
      row("level set", 256, "vtkSDFOpenVDBWriter (build)", built, ref);
    }
  }
#endif
  if (base.Ok && evaluateNs > 0.0)
  {
    std::printf("\nvtkSampleFunction on the tree (FunctionValue per point): %.1f ns of CPU per "
                "point, %.2fx Evaluate (%.1f ns)\n",
      vtkPerPoint(base), vtkPerPoint(base) / evaluateNs, evaluateNs);
  }
  std::printf(
    "\nspeed-up: wall-clock ratio to the row marked base (for vtkSDFSampler: vtkSampleFunction "
    "on the filters' threads); CPU speed-up: the same by CPU time. CPU ms: user + system time "
    "of all threads. peak MiB: growth of the resident set of the process that ran the "
    "row (ru_maxrss); buffer MiB: largest grid buffer held. Level-set rows: evaluations = "
    "active voxels.\n");
  double load[3];
  if (getloadavg(load, 3) == 3)
  {
    std::printf("load average at the end: %.2f %.2f %.2f\n", load[0], load[1], load[2]);
  }
  return 0;
}
