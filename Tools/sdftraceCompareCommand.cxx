// sdftraceCompareCommand.cxx -- the `compare` sub-command of the sdftrace tool: sphere
// tracing against marching cubes on one scene.
//
// For each resolution it meshes the SDF (vtkSDFMesher), measures the mesh against the
// SDF (vtkSDFMeshAccuracy) and renders it with the same camera, lights and props as the
// sphere-traced frame, then writes compare.csv (one row per resolution), compare.png (the
// traced frame, then each mesh's) and plot.png, drawn from compare.csv by
// sdftrace_compare_plot.py (installed beside the binary, in share/sdftrace/) when
// /usr/bin/python3 (or $SDFTRACE_PYTHON) has matplotlib. `sdftrace compare --help`
// lists the options.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceOptionParser.h"
#include "sdftraceScene.h"

#include "vtkActor.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFMapper.h"
#include "vtkSDFMeshAccuracy.h"
#include "vtkSDFMesher.h"
#include "vtkSDFNode.h"
#include "vtkSDFSampler.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

#ifndef SDFTRACE_PLOT_SCRIPT_FROM_BINDIR
#define SDFTRACE_PLOT_SCRIPT_FROM_BINDIR "../share/sdftrace/sdftrace_compare_plot.py"
#endif

namespace
{
using namespace sdftrace_cli;

struct CompareOptions
{
  std::string Scene;
  std::string OutDir;
  std::vector<int> Resolutions = { 32, 64, 128 };
  int Size[2] = { 400, 300 };
  int Frames = 3;
  bool Dense = false;
  bool HaveTime = false;
  double Time = 0.0;
};

bool ParseCompareOptions(int argc, char** argv, CompareOptions& o, int& status)
{
  OptionParser p("compare",
    "Meshes the SDF by marching cubes at each resolution and compares each mesh with the SDF "
    "(vertex distance error) and its rendering with the sphere-traced one (same camera, "
    "lights and props; shadows and ambient occlusion off). Writes DIR/compare.csv, "
    "DIR/compare.png (traced, then each mesh) and DIR/plot.png (by sdftrace_compare_plot.py "
    "beside the binary, when Python has matplotlib).");
  p.Positional("SCENE.json", &o.Scene, "the scene (default: the embedded default scene)");
  p.IntegerList("--resolutions", "32,64,128", &o.Resolutions, "grid points per axis of each mesh")
    .Range(8, 2048);
  p.Integers("--size", "W H", 2, o.Size, "window size in pixels (default 400 300)").Range(16, 4096);
  p.Integer("--frames", "N", &o.Frames, "frames timed per rendering (default 3)").Range(1, 1000);
  p.Flag("--dense", &o.Dense, "mesh the whole grid instead of only the blocks near the surface");
  p.Number("--time", "T", &o.Time, "scene time (animated parameters)").Seen(&o.HaveTime);
  p.String("--out-dir", "DIR", &o.OutDir, "where the outputs go, created if need be")
    .Required()
    .NonEmpty();
  return p.Parse(argc, argv, status);
}

// Mesh rendering in VTK has neither soft shadows nor ambient occlusion, nor step or
// distance colouring: compare like with like. Returns whether per-node colours are on
// (the meshes then get them as vertex colours).
bool MakeComparable(vtkSDFMapper* mapper)
{
  mapper->SetShadows(false);
  mapper->SetAmbientOcclusion(false);
  const int mode = mapper->GetColoringMode();
  if (mode != vtkSDFMapper::SOLID && mode != vtkSDFMapper::NODES)
  {
    std::cout << "sdftrace: compare uses solid colouring instead of '"
              << (mode == vtkSDFMapper::STEPS ? "steps" : "distance") << "'\n";
    mapper->SetColoringModeToSolid();
  }
  return mapper->GetColoringMode() == vtkSDFMapper::NODES;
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
  const double t0 = NowMs();
  for (int i = 0; i < frames; ++i)
  {
    win->Render();
  }
  return (NowMs() - t0) / frames;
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

// The per-node colours of the SDF at the mesh's vertices, as direct RGB scalars.
void ColorByNodes(vtkPolyData* mesh, vtkSDFNode* sdf, vtkPolyDataMapper* mapper)
{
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
        static_cast<unsigned char>(std::lround(255.0f * std::min(1.0f, std::max(0.0f, c[k + 1])))));
    }
  }
  mesh->GetPointData()->SetScalars(colors);
  mapper->ScalarVisibilityOn();
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUsePointData();
}

// The window, the sphere-traced frame every mesh is compared with, and what each
// resolution adds to the outputs.
class Comparison
{
public:
  Comparison(vtkSDFScene* scene, const CompareOptions& o)
    : Scene(scene)
    , Options(o)
  {
  }

  /** Builds the scene and times and grabs the sphere-traced frame. */
  bool RenderTraced();
  /** Meshes at n^3 points, measures the mesh, renders it in place of the SDF. */
  bool CompareResolution(int n);
  /** compare.csv and compare.png. */
  bool WriteOutputs(const std::string& csvPath, const std::string& pngPath);

private:
  vtkSDFScene* Scene;
  const CompareOptions& Options;
  bool NodeColors = false;
  ErrorCounter Errors;
  vtkNew<vtkRenderer> Ren;
  vtkNew<vtkRenderWindow> Win;
  vtkSmartPointer<vtkSDFSceneImporter> Importer;
  vtkSmartPointer<vtkMapper> SDFMapper;
  vtkSmartPointer<vtkImageData> Traced;
  double TracedMs = 0.0;
  vtkNew<vtkImageAppend> SideBySide;
  std::ostringstream CSV;
};

bool Comparison::RenderTraced()
{
  this->Win->SetOffScreenRendering(1);
  this->Win->AddRenderer(this->Ren);
  this->Importer = ImportScene(this->Scene, this->Win);
  if (!this->Importer)
  {
    return false;
  }
  this->Win->SetSize(this->Options.Size[0], this->Options.Size[1]);
  this->NodeColors = MakeComparable(this->Importer->GetSDFMapper());
  this->Errors.Watch(this->Importer->GetSDFMapper());
  this->Ren->ResetCameraClippingRange();
  this->TracedMs = TimeFrames(this->Win, this->Options.Frames);
  if (this->Errors.Count)
  {
    return false;
  }
  this->Traced = Grab(this->Win);
  this->SDFMapper = this->Importer->GetSDFActor()->GetMapper();
  this->SideBySide->SetAppendAxis(0);
  this->SideBySide->AddInputData(this->Traced);
  this->CSV << "resolution,path,triangles,points,mesh_bytes,grid_bytes,meshing_ms,max_error,"
               "rms_error,max_error_voxels,traced_frame_ms,mesh_frame_ms,mean_image_difference\n";
  std::cout << "sdftrace: sphere-traced frame " << std::fixed << std::setprecision(1)
            << this->TracedMs << " ms (" << this->Options.Size[0] << "x" << this->Options.Size[1]
            << ", shadows and AO off)\n";
  return true;
}

bool Comparison::CompareResolution(int n)
{
  vtkSDFNode* sdf = this->Scene->GetSDF();
  const bool sparse = !this->Options.Dense;
  vtkNew<vtkSDFMesher> mesher;
  this->Errors.WatchAlgorithm(mesher);
  mesher->SetSDF(sdf);
  mesher->SetSampleDimensions(n, n, n);
  mesher->SetSparse(sparse);
  const double t0 = NowMs();
  mesher->Update();
  const double meshingMs = NowMs() - t0;
  if (this->Errors.Count)
  {
    return false;
  }
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(mesher->GetOutput());

  vtkNew<vtkSDFMeshAccuracy> accuracy;
  this->Errors.WatchAlgorithm(accuracy);
  accuracy->SetInputData(mesh);
  accuracy->SetSDF(sdf);
  accuracy->Update();
  if (this->Errors.Count)
  {
    return false;
  }
  double spacing[3];
  int ext[6];
  double origin[3];
  vtkNew<vtkSDFSampler> grid; // only for the voxel size of this resolution
  grid->SetSDF(sdf);
  grid->SetSampleDimensions(n, n, n);
  grid->ComputeGrid(ext, origin, spacing);
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });

  // The same actor: same property, lights and camera as the traced frame.
  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputData(mesh);
  meshMapper->ScalarVisibilityOff();
  if (this->NodeColors)
  {
    ColorByNodes(mesh, sdf, meshMapper);
  }
  vtkActor* actor = this->Importer->GetSDFActor();
  actor->SetMapper(meshMapper);
  this->Ren->ResetCameraClippingRange();
  const double meshMs = TimeFrames(this->Win, this->Options.Frames);
  vtkSmartPointer<vtkImageData> image = Grab(this->Win);
  actor->SetMapper(this->SDFMapper);
  const double diff = MeanDifference(this->Traced, image);
  this->SideBySide->AddInputData(image);

  const double maxError = accuracy->GetMaxDistanceError();
  this->CSV << n << "," << (sparse ? "sparse" : "dense") << "," << mesh->GetNumberOfPolys() << ","
            << mesh->GetNumberOfPoints() << ","
            << static_cast<long long>(mesh->GetActualMemorySize()) * 1024 << ","
            << mesher->GetGridBytes() << "," << std::setprecision(3) << meshingMs << ","
            << std::setprecision(6) << maxError << "," << accuracy->GetRMSDistanceError() << ","
            << maxError / voxel << "," << std::setprecision(3) << this->TracedMs << "," << meshMs
            << "," << std::setprecision(6) << diff << "\n";
  std::cout << "sdftrace: " << n << "^3: " << mesh->GetNumberOfPolys() << " triangles, "
            << std::setprecision(1) << meshingMs << " ms to mesh, max error "
            << std::setprecision(4) << maxError / voxel << " voxel, frame " << std::setprecision(1)
            << meshMs << " ms, image difference " << std::setprecision(4) << diff << "\n";
  return true;
}

bool Comparison::WriteOutputs(const std::string& csvPath, const std::string& pngPath)
{
  if (!WriteTextAtomically(this->CSV.str(), csvPath))
  {
    return false;
  }
  std::cout << "sdftrace: wrote " << csvPath << "\n";
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(this->SideBySide->GetOutputPort());
  if (!WriteAtomically(png.Get(), pngPath, this->Errors))
  {
    return false;
  }
  std::cout << "sdftrace: wrote " << pngPath << " (left to right: sphere traced, then the mesh at";
  for (int n : this->Options.Resolutions)
  {
    std::cout << " " << n << "^3";
  }
  std::cout << ")\n";
  return true;
}

// sdftrace_compare_plot.py where the build and the install put it: relative to the
// directory of the running binary, so a moved install still finds it.
std::string PlotScriptPath()
{
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
  {
    return std::string();
  }
  return (exe.parent_path() / SDFTRACE_PLOT_SCRIPT_FROM_BINDIR).lexically_normal().string();
}

// Runs `python script csv png`; returns its exit status (-1 if it did not run).
int RunPython(const std::string& script, const std::string& csv, const std::string& png)
{
  const char* env = std::getenv("SDFTRACE_PYTHON");
  const std::string python = env && *env ? env : "/usr/bin/python3";
  std::vector<char*> args = { const_cast<char*>(python.c_str()), const_cast<char*>(script.c_str()),
    const_cast<char*>(csv.c_str()), const_cast<char*>(png.c_str()), nullptr };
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

// The plot is a convenience: without it compare still succeeds, and says why.
void Plot(const std::string& csvPath, const std::string& plotPath)
{
  const std::string script = PlotScriptPath();
  std::error_code ec;
  if (script.empty() || !std::filesystem::is_regular_file(script, ec))
  {
    std::cout << "sdftrace: plot skipped: the plot script '" << script
              << "' is missing; compare.csv has the numbers\n";
    return;
  }
  const int status = RunPython(script, csvPath, plotPath);
  if (status == 0)
  {
    std::cout << "sdftrace: wrote " << plotPath << " (plotted by " << script << ")\n";
  }
  else if (status == 3)
  {
    std::cout << "sdftrace: plot skipped: matplotlib is not available to /usr/bin/python3 "
                 "(install python3-matplotlib); compare.csv has the numbers\n";
  }
  else
  {
    std::cout << "sdftrace: plot skipped: the Python plot script " << script << " failed (status "
              << status << "); compare.csv has the numbers\n";
  }
}
}

//------------------------------------------------------------------------------
// `compare` once its options are read.
static int RunCompare(CompareOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene, o.HaveTime, o.Time);
  if (!scene)
  {
    return 1;
  }
  const std::string csvPath = o.OutDir + "/compare.csv";
  if (!vtksys::SystemTools::MakeDirectory(o.OutDir) ||
    !vtksys::SystemTools::FileIsDirectory(o.OutDir) || !CheckWritable(csvPath))
  {
    std::cerr << "sdftrace: cannot create or write the directory '" << o.OutDir << "'\n";
    return 1;
  }

  Comparison comparison(scene, o);
  if (!comparison.RenderTraced())
  {
    return 1;
  }
  for (int n : o.Resolutions)
  {
    if (!comparison.CompareResolution(n))
    {
      return 1;
    }
  }
  if (!comparison.WriteOutputs(csvPath, o.OutDir + "/compare.png"))
  {
    return 1;
  }
  Plot(csvPath, o.OutDir + "/plot.png");
  return 0;
}

//------------------------------------------------------------------------------
int CompareCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseCompareOptions, RunCompare);
}
