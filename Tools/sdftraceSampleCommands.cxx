// sdftraceSampleCommands.cxx -- the sampling, meshing and comparison sub-commands of the
// sdftrace tool.
//
//   sdftrace sample [SCENE.json] [--bounds X0 X1 Y0 Y1 Z0 Z1] [--dims NX NY NZ | --spacing H]
//                   [--narrow-band W] [--gradient] [--time T] [--memory-limit MIB]
//                   --out f.vti
//   sdftrace mesh [SCENE.json] [--bounds ...] [--dims ... | --spacing H] [--iso V] [--sparse]
//                 [--no-normals] [--time T] [--memory-limit MIB] --out f.vtp|f.stl|f.ply
//   sdftrace compare [SCENE.json] [--resolutions 32,64,128] [--size W H] [--frames N]
//                    [--dense] [--time T] --out-dir DIR
//
// `sample` writes the SDF on a grid (vtkSDFSampler), `mesh` its zero surface
// (vtkSDFMesher), `compare` meshes at several resolutions and compares each mesh with
// the SDF (vtkSDFMeshAccuracy) and its rendering with the sphere-traced one (same
// camera, lights and props). Without SCENE.json they use the embedded default scene;
// without --bounds, the SDF's bounds (padded); without --dims or --spacing, 128^3
// points. Outputs are written to a temporary name and renamed, so a failure never leaves
// a half-written file; every error exits non-zero with a message.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceScene.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPLYWriter.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFMapper.h"
#include "vtkSDFMeshAccuracy.h"
#include "vtkSDFMesher.h"
#include "vtkSDFNode.h"
#include "vtkSDFSampler.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneBuilder.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace
{
using namespace sdftrace_cli;

int Usage(const char* message)
{
  if (message)
  {
    std::cerr << "sdftrace: " << message << "\n";
  }
  std::cerr
    << "usage: sdftrace sample [SCENE.json] [--bounds X0 X1 Y0 Y1 Z0 Z1]\n"
       "                       [--dims NX NY NZ | --spacing H] [--narrow-band W] [--gradient]\n"
       "                       [--time T] [--memory-limit MIB] --out f.vti\n"
       "       sdftrace mesh [SCENE.json] [--bounds ...] [--dims ... | --spacing H] [--iso V]\n"
       "                     [--sparse] [--no-normals] [--time T] [--memory-limit MIB]\n"
       "                     --out f.vtp|f.stl|f.ply\n"
       "       sdftrace compare [SCENE.json] [--resolutions 32,64,128] [--size W H]\n"
       "                        [--frames N] [--dense] [--time T] --out-dir DIR\n";
  return 2;
}

double Now()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

std::string Extension(const std::string& path)
{
  std::string e = vtksys::SystemTools::GetFilenameLastExtension(path);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// Options shared by `sample` and `mesh`.
struct GridOptions
{
  std::string Scene;
  std::string Out;
  bool HaveBounds = false;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool HaveDims = false;
  int Dims[3] = { 128, 128, 128 };
  double Spacing = 0.0;
  bool HaveTime = false;
  double Time = 0.0;
  double MemoryLimit = 0.0;
};

// The scene of a `sample` or `mesh` command at its time, once its output is known to be
// writable; nullptr after printing why not.
vtkSmartPointer<vtkSDFScene> LoadGridScene(const GridOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene);
  if (!scene || !CheckWritable(o.Out))
  {
    return nullptr;
  }
  if (o.HaveTime)
  {
    scene->SetTime(o.Time);
  }
  return scene;
}

// Parses option argv[i] if it is a shared one: 1 consumed, 0 not ours, -1 usage error
// (printed).
int ParseGridOption(int argc, char** argv, int& i, GridOptions& o, int& status)
{
  const std::string a = argv[i];
  auto need = [&](int n) { return i + n < argc; };
  if (a == "--bounds" && need(6))
  {
    for (int k = 0; k < 6; ++k)
    {
      if (!ParseNumber(argv[i + 1 + k], o.Bounds[k]))
      {
        status = Usage("--bounds needs six numbers X0 X1 Y0 Y1 Z0 Z1");
        return -1;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      if (!(o.Bounds[2 * k] < o.Bounds[2 * k + 1]))
      {
        status = Usage("--bounds are empty: each minimum must be below its maximum");
        return -1;
      }
    }
    o.HaveBounds = true;
    i += 6;
    return 1;
  }
  if (a == "--dims" && need(3))
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!ParseInt(argv[i + 1 + k], 2, 1 << 20, o.Dims[k]))
      {
        status = Usage("--dims needs three integers of at least 2");
        return -1;
      }
    }
    o.HaveDims = true;
    i += 3;
    return 1;
  }
  if (a == "--spacing" && need(1))
  {
    if (!ParseNumber(argv[++i], o.Spacing) || !(o.Spacing > 0.0))
    {
      status = Usage("--spacing needs a positive number");
      return -1;
    }
    return 1;
  }
  if (a == "--time" && need(1))
  {
    if (!ParseNumber(argv[++i], o.Time))
    {
      status = Usage("--time needs a number");
      return -1;
    }
    o.HaveTime = true;
    return 1;
  }
  if (a == "--memory-limit" && need(1))
  {
    if (!ParseNumber(argv[++i], o.MemoryLimit) || !(o.MemoryLimit > 0.0))
    {
      status = Usage("--memory-limit needs a positive number of MiB");
      return -1;
    }
    return 1;
  }
  if (a == "--out" && need(1))
  {
    o.Out = argv[++i];
    return 1;
  }
  if (!a.empty() && a[0] != '-' && o.Scene.empty())
  {
    o.Scene = a;
    return 1;
  }
  return 0;
}

// Copies the grid options onto a sampler or mesher (same properties).
template <class Filter>
void ApplyGrid(Filter* f, const GridOptions& o)
{
  if (o.HaveBounds)
  {
    f->SetModelBounds(o.Bounds);
  }
  if (o.Spacing > 0.0)
  {
    f->SetSpacing(o.Spacing);
  }
  else
  {
    f->SetSampleDimensions(o.Dims[0], o.Dims[1], o.Dims[2]);
  }
  f->SetMemoryLimit(o.MemoryLimit);
}

// Image of the window's back buffer after a render.
vtkSmartPointer<vtkImageData> Grab(vtkRenderWindow* win)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(win);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

double TimeFrames(vtkRenderWindow* win, int frames)
{
  win->Render(); // warm-up: shader compilation, buffer upload
  const double t0 = Now();
  for (int i = 0; i < frames; ++i)
  {
    win->Render();
  }
  return (Now() - t0) / frames;
}

// Mean absolute difference of two RGB(A) images, in [0, 1].
double MeanDifference(vtkImageData* a, vtkImageData* b)
{
  auto* pa = vtkUnsignedCharArray::SafeDownCast(a->GetPointData()->GetScalars());
  auto* pb = vtkUnsignedCharArray::SafeDownCast(b->GetPointData()->GetScalars());
  if (!pa || !pb || pa->GetNumberOfTuples() != pb->GetNumberOfTuples() ||
    pa->GetNumberOfComponents() != pb->GetNumberOfComponents())
  {
    return std::nan("");
  }
  const int nc = std::min(3, pa->GetNumberOfComponents());
  double sum = 0.0;
  for (vtkIdType i = 0; i < pa->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < nc; ++c)
    {
      sum += std::abs(static_cast<int>(pa->GetTypedComponent(i, c)) -
        static_cast<int>(pb->GetTypedComponent(i, c)));
    }
  }
  return sum / (255.0 * nc * pa->GetNumberOfTuples());
}

// The plot, drawn by matplotlib. Exit status 3 means matplotlib is missing.
const char* PlotScript = R"PY(
import csv, os, sys
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except Exception as e:
    sys.stderr.write("matplotlib unavailable: %s\n" % e)
    sys.exit(3)
rows = list(csv.DictReader(open(sys.argv[1])))
n = [int(r["resolution"]) for r in rows]
col = lambda k: [float(r[k]) for r in rows]
fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
ax[0].loglog(n, col("max_error"), "o-", label="max |sdf(v)|")
ax[0].loglog(n, col("rms_error"), "s-", label="RMS |sdf(v)|")
ax[0].set_xlabel("grid points per axis")
ax[0].set_ylabel("mesh vertex error (scene units)")
ax[0].set_title("Mesh accuracy")
ax[0].legend()
ax[1].semilogy(n, col("traced_frame_ms"), "o-", label="sphere-traced frame")
ax[1].semilogy(n, col("mesh_frame_ms"), "s-", label="mesh frame")
ax[1].semilogy(n, col("meshing_ms"), "^-", label="meshing")
ax[1].set_xlabel("grid points per axis")
ax[1].set_ylabel("ms")
ax[1].set_title("Time")
ax[1].legend()
ax[2].plot(n, col("mean_image_difference"), "o-", color="C3", label="image difference")
ax[2].set_xlabel("grid points per axis")
ax[2].set_ylabel("mean |traced - mesh| (0..1)")
ax2 = ax[2].twinx()
ax2.semilogy(n, col("triangles"), "s--", color="C4", label="triangles")
ax2.set_ylabel("triangles")
ax[2].set_title("Traced vs mesh render")
fig.tight_layout()
tmp = sys.argv[2] + ".tmp%d.png" % os.getpid()
fig.savefig(tmp, dpi=90)
os.replace(tmp, sys.argv[2])
)PY";

// Runs `python -c PlotScript csv png`; returns its exit status (-1 if it did not run).
int RunPlot(const std::string& csv, const std::string& png)
{
  const char* env = std::getenv("SDFTRACE_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  std::vector<char*> args = { const_cast<char*>(python.c_str()), const_cast<char*>("-c"),
    const_cast<char*>(PlotScript), const_cast<char*>(csv.c_str()), const_cast<char*>(png.c_str()),
    nullptr };
  pid_t pid;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, args.data(), environ) != 0)
  {
    return -1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status))
  {
    return -1;
  }
  return WEXITSTATUS(status);
}
}

//------------------------------------------------------------------------------
int SampleCommand(int argc, char** argv)
{
  GridOptions o;
  double band = 0.0;
  bool gradient = false;
  bool spacingAndDims = false;
  for (int i = 0; i < argc; ++i)
  {
    int status = 0;
    const int parsed = ParseGridOption(argc, argv, i, o, status);
    if (parsed < 0)
    {
      return status;
    }
    if (parsed > 0)
    {
      continue;
    }
    const std::string a = argv[i];
    if (a == "--narrow-band" && i + 1 < argc)
    {
      if (!ParseNumber(argv[++i], band) || !(band > 0.0))
      {
        return Usage("--narrow-band needs a positive width (scene units)");
      }
    }
    else if (a == "--gradient")
    {
      gradient = true;
    }
    else
    {
      return Usage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  spacingAndDims = o.HaveDims && o.Spacing > 0.0;
  if (spacingAndDims)
  {
    return Usage("give --dims or --spacing, not both");
  }
  if (o.Out.empty())
  {
    return Usage("sample needs --out f.vti");
  }
  if (Extension(o.Out) != ".vti")
  {
    return Usage("sample writes VTK XML images: --out must end in .vti");
  }
  vtkSmartPointer<vtkSDFScene> scene = LoadGridScene(o);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkNew<vtkSDFSampler> sampler;
  errors.WatchAlgorithm(sampler);
  sampler->SetSDF(scene->GetSDF());
  ApplyGrid(sampler.Get(), o);
  sampler->SetComputeGradients(gradient);
  sampler->SetNarrowBand(band > 0.0);
  sampler->SetBandWidth(band);
  const double t0 = Now();
  sampler->Update();
  const double ms = Now() - t0;
  vtkImageData* image = sampler->GetOutput();
  if (errors.Count || image->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(image);
  // Inline base64 data: ParaView's 5.11 reader misparses some appended blocks.
  writer->SetDataModeToBinary();
  if (!WriteAtomically(writer.Get(), o.Out, errors))
  {
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  std::cout << "sdftrace: wrote " << o.Out << " (" << dims[0] << "x" << dims[1] << "x" << dims[2]
            << " points, " << std::fixed << std::setprecision(1) << ms << " ms";
  if (band > 0.0)
  {
    std::cout << ", narrow band " << band << ": " << sampler->GetNumberOfSkippedBlocks() << " of "
              << sampler->GetNumberOfBlocks() << " blocks skipped";
  }
  std::cout << ")\n";
  return 0;
}

//------------------------------------------------------------------------------
int MeshCommand(int argc, char** argv)
{
  GridOptions o;
  double iso = 0.0;
  bool sparse = false;
  bool normals = true;
  for (int i = 0; i < argc; ++i)
  {
    int status = 0;
    const int parsed = ParseGridOption(argc, argv, i, o, status);
    if (parsed < 0)
    {
      return status;
    }
    if (parsed > 0)
    {
      continue;
    }
    const std::string a = argv[i];
    if (a == "--iso" && i + 1 < argc)
    {
      if (!ParseNumber(argv[++i], iso))
      {
        return Usage("--iso needs a number");
      }
    }
    else if (a == "--sparse")
    {
      sparse = true;
    }
    else if (a == "--no-normals")
    {
      normals = false;
    }
    else
    {
      return Usage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  if (o.HaveDims && o.Spacing > 0.0)
  {
    return Usage("give --dims or --spacing, not both");
  }
  if (o.Out.empty())
  {
    return Usage("mesh needs --out f.vtp|f.stl|f.ply");
  }
  const std::string ext = Extension(o.Out);
  if (ext != ".vtp" && ext != ".stl" && ext != ".ply")
  {
    return Usage("mesh writes .vtp, .stl or .ply: unknown extension of --out");
  }
  vtkSmartPointer<vtkSDFScene> scene = LoadGridScene(o);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkNew<vtkSDFMesher> mesher;
  errors.WatchAlgorithm(mesher);
  mesher->SetSDF(scene->GetSDF());
  ApplyGrid(mesher.Get(), o);
  mesher->SetIsoValue(iso);
  mesher->SetSparse(sparse);
  mesher->SetComputeNormals(normals);
  const double t0 = Now();
  mesher->Update();
  const double ms = Now() - t0;
  vtkPolyData* mesh = mesher->GetOutput();
  if (errors.Count)
  {
    return 1;
  }
  if (mesh->GetNumberOfPolys() == 0)
  {
    std::cerr << "sdftrace: the surface does not cross the grid (no triangles)\n";
    return 1;
  }
  bool ok;
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetDataModeToBinary();
    ok = WriteAtomically(writer.Get(), o.Out, errors);
  }
  else if (ext == ".stl")
  {
    vtkNew<vtkSTLWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileTypeToBinary();
    ok = WriteAtomically(writer.Get(), o.Out, errors);
  }
  else
  {
    vtkNew<vtkPLYWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileTypeToBinary();
    ok = WriteAtomically(writer.Get(), o.Out, errors);
  }
  if (!ok)
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << o.Out << " (" << mesh->GetNumberOfPolys() << " triangles, "
            << mesh->GetNumberOfPoints() << " points, " << (sparse ? "sparse" : "dense") << ", "
            << std::fixed << std::setprecision(1) << ms << " ms)\n";
  return 0;
}

//------------------------------------------------------------------------------
int CompareCommand(int argc, char** argv)
{
  std::string scenePath;
  std::string outDir;
  std::vector<int> resolutions = { 32, 64, 128 };
  int size[2] = { 400, 300 };
  int frames = 3;
  bool sparse = true;
  bool haveTime = false;
  double time = 0.0;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto need = [&](int n) { return i + n < argc; };
    if (a == "--resolutions" && need(1))
    {
      resolutions.clear();
      std::stringstream list(argv[++i]);
      std::string item;
      while (std::getline(list, item, ','))
      {
        int n;
        if (!ParseInt(item.c_str(), 8, 2048, n))
        {
          return Usage("--resolutions needs a comma-separated list of integers in [8, 2048]");
        }
        resolutions.push_back(n);
      }
      if (resolutions.empty())
      {
        return Usage("--resolutions needs at least one resolution");
      }
    }
    else if (a == "--size" && need(2))
    {
      if (!ParseInt(argv[i + 1], 16, 4096, size[0]) || !ParseInt(argv[i + 2], 16, 4096, size[1]))
      {
        return Usage("--size needs two integers in [16, 4096]");
      }
      i += 2;
    }
    else if (a == "--frames" && need(1))
    {
      if (!ParseInt(argv[++i], 1, 1000, frames))
      {
        return Usage("--frames needs an integer in [1, 1000]");
      }
    }
    else if (a == "--dense")
    {
      sparse = false;
    }
    else if (a == "--time" && need(1))
    {
      if (!ParseNumber(argv[++i], time))
      {
        return Usage("--time needs a number");
      }
      haveTime = true;
    }
    else if (a == "--out-dir" && need(1))
    {
      outDir = argv[++i];
    }
    else if (!a.empty() && a[0] != '-' && scenePath.empty())
    {
      scenePath = a;
    }
    else
    {
      return Usage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  if (outDir.empty())
  {
    return Usage("compare needs --out-dir DIR");
  }
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(scenePath);
  if (!scene)
  {
    return 1;
  }
  if (haveTime)
  {
    scene->SetTime(time);
  }
  if (!vtksys::SystemTools::MakeDirectory(outDir) ||
    !vtksys::SystemTools::FileIsDirectory(outDir) || !CheckWritable(outDir + "/compare.csv"))
  {
    std::cerr << "sdftrace: cannot create or write the directory '" << outDir << "'\n";
    return 1;
  }
  // VTK's mesh rendering has neither soft shadows nor ambient occlusion, nor step or
  // distance colouring: compare like with like. Per-node colours become vertex colours.
  scene->SetShadows(false);
  scene->SetAmbientOcclusion(false);
  if (scene->GetColoringMode() != vtkSDFScene::SOLID_COLORING &&
    scene->GetColoringMode() != vtkSDFScene::NODE_COLORING)
  {
    std::cout << "sdftrace: compare uses solid colouring instead of '"
              << scene->GetColoringModeAsString() << "'\n";
    scene->SetColoringMode(vtkSDFScene::SOLID_COLORING);
  }
  const bool nodeColors = scene->GetColoringMode() == vtkSDFScene::NODE_COLORING;

  ErrorCounter errors;
  vtkNew<vtkRenderer> ren;
  vtkNew<vtkRenderWindow> win;
  win->SetOffScreenRendering(1);
  win->AddRenderer(ren);
  win->SetSize(size[0], size[1]);
  vtkNew<vtkSDFSceneBuilder> builder;
  builder->SetScene(scene);
  errors.Watch(builder);
  errors.Watch(builder->GetSDFMapper());
  if (!builder->Build(ren))
  {
    return 1;
  }
  ren->ResetCameraClippingRange();
  const double tracedMs = TimeFrames(win, frames);
  if (errors.Count)
  {
    return 1;
  }
  vtkSmartPointer<vtkImageData> traced = Grab(win);
  vtkActor* actor = builder->GetSDFActor();
  vtkSmartPointer<vtkMapper> sdfMapper = actor->GetMapper();

  vtkNew<vtkImageAppend> sideBySide;
  sideBySide->SetAppendAxis(0);
  sideBySide->AddInputData(traced);

  std::ostringstream csv;
  csv << "resolution,path,triangles,points,mesh_bytes,grid_bytes,meshing_ms,max_error,rms_error,"
         "max_error_voxels,traced_frame_ms,mesh_frame_ms,mean_image_difference\n";
  std::cout << "sdftrace: sphere-traced frame " << std::fixed << std::setprecision(1) << tracedMs
            << " ms (" << size[0] << "x" << size[1] << ", shadows and AO off)\n";
  for (int n : resolutions)
  {
    vtkNew<vtkSDFMesher> mesher;
    errors.WatchAlgorithm(mesher);
    mesher->SetSDF(scene->GetSDF());
    mesher->SetSampleDimensions(n, n, n);
    mesher->SetSparse(sparse);
    const double t0 = Now();
    mesher->Update();
    const double meshingMs = Now() - t0;
    if (errors.Count)
    {
      return 1;
    }
    vtkNew<vtkPolyData> mesh;
    mesh->ShallowCopy(mesher->GetOutput());

    vtkNew<vtkSDFMeshAccuracy> accuracy;
    errors.WatchAlgorithm(accuracy);
    accuracy->SetInputData(mesh);
    accuracy->SetSDF(scene->GetSDF());
    accuracy->Update();
    if (errors.Count)
    {
      return 1;
    }
    double spacing[3];
    int ext[6];
    double origin[3];
    vtkNew<vtkSDFSampler> grid; // only for the voxel size of this resolution
    grid->SetSDF(scene->GetSDF());
    grid->SetSampleDimensions(n, n, n);
    grid->ComputeGrid(ext, origin, spacing);
    const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });

    vtkNew<vtkPolyDataMapper> meshMapper;
    meshMapper->SetInputData(mesh);
    meshMapper->ScalarVisibilityOff();
    if (nodeColors)
    {
      vtkSDFNode* sdf = scene->GetSDF();
      sdf->Update();
      vtkNew<vtkUnsignedCharArray> colors;
      colors->SetName("NodeColors");
      colors->SetNumberOfComponents(3);
      colors->SetNumberOfTuples(mesh->GetNumberOfPoints());
      for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
      {
        double x[3];
        mesh->GetPoint(i, x);
        const glm::vec4 c = sdf->EvaluateColor(glm::vec3(x[0], x[1], x[2]));
        for (int k = 0; k < 3; ++k)
        {
          colors->SetTypedComponent(i, k,
            static_cast<unsigned char>(
              std::lround(255.0f * std::min(1.0f, std::max(0.0f, c[k + 1])))));
        }
      }
      mesh->GetPointData()->SetScalars(colors);
      meshMapper->ScalarVisibilityOn();
      meshMapper->SetColorModeToDirectScalars();
      meshMapper->SetScalarModeToUsePointData();
    }
    actor->SetMapper(meshMapper);
    ren->ResetCameraClippingRange();
    const double meshMs = TimeFrames(win, frames);
    vtkSmartPointer<vtkImageData> image = Grab(win);
    actor->SetMapper(sdfMapper);
    const double diff = MeanDifference(traced, image);
    sideBySide->AddInputData(image);

    csv << n << "," << (sparse ? "sparse" : "dense") << "," << mesh->GetNumberOfPolys() << ","
        << mesh->GetNumberOfPoints() << ","
        << static_cast<long long>(mesh->GetActualMemorySize()) * 1024 << ","
        << mesher->GetGridBytes() << "," << std::setprecision(3) << meshingMs << ","
        << std::setprecision(6) << accuracy->GetMaxDistanceError() << ","
        << accuracy->GetRMSDistanceError() << "," << accuracy->GetMaxDistanceError() / voxel << ","
        << std::setprecision(3) << tracedMs << "," << meshMs << "," << std::setprecision(6) << diff
        << "\n";
    std::cout << "sdftrace: " << n << "^3: " << mesh->GetNumberOfPolys() << " triangles, "
              << std::setprecision(1) << meshingMs << " ms to mesh, max error "
              << std::setprecision(4) << accuracy->GetMaxDistanceError() / voxel << " voxel, frame "
              << std::setprecision(1) << meshMs << " ms, image difference " << std::setprecision(4)
              << diff << "\n";
  }

  const std::string csvPath = outDir + "/compare.csv";
  const std::string pngPath = outDir + "/compare.png";
  const std::string plotPath = outDir + "/plot.png";
  if (!WriteTextAtomically(csv.str(), csvPath))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << csvPath << "\n";
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(sideBySide->GetOutputPort());
  if (!WriteAtomically(png.Get(), pngPath, errors))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << pngPath << " (left to right: sphere traced, then the mesh at";
  for (int n : resolutions)
  {
    std::cout << " " << n << "^3";
  }
  std::cout << ")\n";

  const int plot = RunPlot(csvPath, plotPath);
  if (plot == 0)
  {
    std::cout << "sdftrace: wrote " << plotPath << "\n";
  }
  else if (plot == 3)
  {
    std::cout << "sdftrace: plot skipped: matplotlib is not available to /usr/bin/python3 "
                 "(install python3-matplotlib); compare.csv has the numbers\n";
  }
  else
  {
    std::cout << "sdftrace: plot skipped: the Python plot script failed (status " << plot
              << "); compare.csv has the numbers\n";
  }
  return 0;
}
