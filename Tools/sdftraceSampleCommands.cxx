// sdftraceSampleCommands.cxx -- the sampling and meshing sub-commands of the sdftrace
// tool: `sample` writes the SDF on a grid (vtkSDFSampler) to a .vti image, `mesh` its
// zero surface (vtkSDFMesher) to .vtp, .stl or .ply.
//
// Without SCENE.json they use the embedded default scene; without --bounds, the SDF's
// bounds (padded); without --dims or --spacing, 128^3 points. Outputs are written to a
// temporary name, checked to the last byte and renamed (sdftraceIO.h), so a failure
// never leaves a half-written file; every error exits non-zero with a message. `sdftrace sample
// --help` and `sdftrace mesh
// --help` list the options.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceOptionParser.h"
#include "sdftraceScene.h"

#include "vtkCellArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPLYWriter.h"
#include "vtkPolyData.h"
#include "vtkSDFMesher.h"
#include "vtkSDFSampler.h"
#include "vtkSDFScene.h"
#include "vtkSTLWriter.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace
{
using namespace sdftrace_cli;

// Options shared by `sample` and `mesh`.
struct GridOptions
{
  std::string Scene;
  std::string Out;
  bool HaveBounds = false;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  int Dims[3] = { 128, 128, 128 };
  double Spacing = 0.0;
  bool HaveTime = false;
  double Time = 0.0;
  double MemoryLimit = 0.0;
};

// The options of both commands: the first part of each command's declaration.
void DeclareGridOptions(OptionParser& p, GridOptions& o)
{
  p.Positional("SCENE.json", &o.Scene, "the scene (default: the embedded default scene)");
  p.Numbers("--bounds", "X0 X1 Y0 Y1 Z0 Z1", 6, o.Bounds,
     "the box sampled (default: the SDF's bounds, padded)")
    .Seen(&o.HaveBounds);
  p.Integers("--dims", "NX NY NZ", 3, o.Dims, "grid points per axis (default 128)")
    .Range(2, 1 << 20);
  p.Number("--spacing", "H", &o.Spacing, "grid spacing, instead of --dims").Positive();
  p.Exclusive("--dims", "--spacing");
  p.Number("--time", "T", &o.Time, "scene time (animated parameters)").Seen(&o.HaveTime);
  p.Number("--memory-limit", "MIB", &o.MemoryLimit,
     "refuse grids needing more memory (default: the available physical memory)")
    .Positive();
}

// The bounds' checks that the parser cannot make (one value against another).
bool CheckGridOptions(const OptionParser& p, const GridOptions& o, int& status)
{
  return !o.HaveBounds || p.CheckBox("--bounds", o.Bounds, status);
}

// The scene of a `sample` or `mesh` command at its time, once its output is known to be
// writable; nullptr after printing why not.
vtkSmartPointer<vtkSDFScene> LoadGridScene(const GridOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene, o.HaveTime, o.Time);
  return scene && CheckWritable(o.Out) ? scene : nullptr;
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

struct SampleOptions : GridOptions
{
  double Band = 0.0;
  bool Gradient = false;
};

bool ParseSampleOptions(int argc, char** argv, SampleOptions& o, int& status)
{
  OptionParser p("sample",
    "Samples the SDF on a regular grid (vtkSDFSampler) into a VTK XML image: point array "
    "Distance, and Gradient with --gradient.");
  DeclareGridOptions(p, o);
  p.Number("--narrow-band", "W", &o.Band,
     "only near the surface: blocks farther than W (scene units) hold W")
    .Positive();
  p.Flag("--gradient", &o.Gradient, "also the SDF's gradient (point array Gradient)");
  p.String("--out", "f.vti", &o.Out, "the image written").Required();
  if (!p.Parse(argc, argv, status) || !CheckGridOptions(p, o, status))
  {
    return false;
  }
  if (Extension(o.Out) != ".vti")
  {
    status = p.Fail("sample writes VTK XML images: --out must end in .vti");
    return false;
  }
  return true;
}

struct MeshOptions : GridOptions
{
  double Iso = 0.0;
  bool Sparse = false;
  bool Normals = true;
};

bool ParseMeshOptions(int argc, char** argv, MeshOptions& o, int& status)
{
  OptionParser p("mesh",
    "Meshes the SDF's zero surface (or --iso) by marching cubes on a grid (vtkSDFMesher), "
    "into .vtp, .stl or .ply by the extension of --out.");
  DeclareGridOptions(p, o);
  p.Number("--iso", "V", &o.Iso, "the iso-value meshed (default 0, the surface)");
  p.Flag("--sparse", &o.Sparse, "sample only the blocks near the surface (same mesh)");
  p.Flag("--no-normals", &o.Normals, "no point normals", false);
  p.String("--out", "f.vtp|f.stl|f.ply", &o.Out, "the mesh written").Required();
  if (!p.Parse(argc, argv, status) || !CheckGridOptions(p, o, status))
  {
    return false;
  }
  const std::string ext = Extension(o.Out);
  if (ext != ".vtp" && ext != ".stl" && ext != ".ply")
  {
    status = p.Fail("mesh writes .vtp, .stl or .ply: unknown extension of --out");
    return false;
  }
  return true;
}

// The size a binary PLY file must have: its header (read back from the file), then per
// element its properties, the face lists holding each polygon's points. -1 when the
// header is cut short or names what this does not know (then the file is refused).
long long BinaryPLYSize(const std::string& file, vtkPolyData* mesh)
{
  std::ifstream in(file, std::ios::binary);
  std::string line;
  long long size = 0;
  long long count = 0;
  long long perItem = 0;
  std::string element;
  auto closeElement = [&]()
  {
    if (element == "face")
    {
      // Only "property list uchar int vertex_indices" varies with the polygons.
      vtkCellArray* polys = mesh->GetPolys();
      size += count * perItem + 4 * (polys->GetNumberOfConnectivityIds());
    }
    else
    {
      size += count * perItem;
    }
  };
  auto typeSize = [](const std::string& t) -> int
  {
    static const char* names[] = { "char", "uchar", "int8", "uint8", "short", "ushort", "int16",
      "uint16", "int", "uint", "int32", "uint32", "float", "float32", "double", "float64" };
    static const int sizes[] = { 1, 1, 1, 1, 2, 2, 2, 2, 4, 4, 4, 4, 4, 4, 8, 8 };
    for (int i = 0; i < 16; ++i)
    {
      if (t == names[i])
      {
        return sizes[i];
      }
    }
    return 0;
  };
  while (std::getline(in, line) && size < (1 << 20))
  {
    size += static_cast<long long>(line.size()) + 1;
    std::istringstream words(line);
    std::string word, type, itemType, name;
    words >> word;
    if (word == "element")
    {
      closeElement();
      perItem = 0;
      words >> element >> count;
    }
    else if (word == "property" && words >> type && type == "list")
    {
      // A face list: the count's size per face here, the items by the polygons above.
      words >> type >> itemType >> name;
      if (element != "face" || typeSize(type) != 1 || typeSize(itemType) != 4)
      {
        return -1;
      }
      perItem += 1;
    }
    else if (word == "property")
    {
      if (typeSize(type) == 0)
      {
        return -1;
      }
      perItem += typeSize(type);
    }
    else if (word == "end_header")
    {
      closeElement();
      return size;
    }
  }
  return -1;
}

// vtkPLYWriter writes by name without checking its writes (and its output string stays
// empty in VTK 9.2): the file must then have the size its own header gives.
bool WritePLY(vtkPolyData* mesh, const std::string& path, ErrorCounter& errors)
{
  AtomicFile file;
  if (!file.Open(path))
  {
    return false;
  }
  vtkNew<vtkPLYWriter> writer;
  errors.WatchAlgorithm(writer);
  writer->SetInputData(mesh);
  writer->SetFileTypeToBinary();
  writer->SetFileName(file.GetTemporaryName().c_str());
  const int before = errors.Count;
  if (!writer->Write() || errors.Count != before)
  {
    std::cerr << "sdftrace: cannot write '" << path << "'\n";
    return false;
  }
  const long long size = BinaryPLYSize(file.GetTemporaryName(), mesh);
  if (size < 0)
  {
    std::cerr << "sdftrace: cannot write '" << path
              << "': its header is cut short (a full disk or the file-size limit?)\n";
    return false;
  }
  return file.Commit(size);
}

// vtkSTLWriter writes by name and does not check its final flush: the file must then
// have the binary STL size, an 84-byte header and 50 bytes per triangle.
bool WriteSTL(vtkPolyData* mesh, const std::string& path, ErrorCounter& errors)
{
  AtomicFile file;
  if (!file.Open(path))
  {
    return false;
  }
  vtkNew<vtkSTLWriter> writer;
  errors.WatchAlgorithm(writer);
  writer->SetInputData(mesh);
  writer->SetFileTypeToBinary();
  writer->SetFileName(file.GetTemporaryName().c_str());
  const int before = errors.Count;
  if (!writer->Write() || errors.Count != before || writer->GetErrorCode() != 0)
  {
    std::cerr << "sdftrace: cannot write '" << path << "'"
              << (writer->GetErrorCode() == vtkErrorCode::OutOfDiskSpaceError
                     ? ": the disk is full or the file-size limit is reached"
                     : "")
              << "\n";
    return false;
  }
  vtkIdType triangles = 0;
  vtkCellArray* polys = mesh->GetPolys();
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
  {
    triangles += std::max<vtkIdType>(0, polys->GetCellSize(c) - 2);
  }
  return file.Commit(84 + 50 * static_cast<long long>(triangles));
}

bool WriteMesh(vtkPolyData* mesh, const std::string& path, ErrorCounter& errors)
{
  const std::string ext = Extension(path);
  if (ext == ".vtp")
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetDataModeToBinary();
    return WriteAtomically(writer.Get(), path, errors);
  }
  return ext == ".stl" ? WriteSTL(mesh, path, errors) : WritePLY(mesh, path, errors);
}

// A sampler or mesher of the scene's SDF on the grid of the options, its errors counted
// by `errors` under the names of the options (the filters' messages name properties).
template <class Filter>
vtkSmartPointer<Filter> MakeGridFilter(
  vtkSDFScene* scene, const GridOptions& o, ErrorCounter& errors)
{
  errors.Rename("SampleDimensions", "--dims");
  errors.Rename("Spacing", "--spacing");
  errors.Rename("MemoryLimit", "--memory-limit");
  errors.Rename("ModelBounds", "--bounds");
  auto filter = vtkSmartPointer<Filter>::New();
  errors.WatchAlgorithm(filter);
  filter->SetSDF(scene->GetSDF());
  ApplyGrid(filter.Get(), o);
  return filter;
}
}

//------------------------------------------------------------------------------
// `sample` once its options are read.
static int RunSample(SampleOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadGridScene(o);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkSmartPointer<vtkSDFSampler> sampler = MakeGridFilter<vtkSDFSampler>(scene, o, errors);
  sampler->SetComputeGradients(o.Gradient);
  sampler->SetNarrowBand(o.Band > 0.0);
  sampler->SetBandWidth(o.Band);
  const double t0 = NowMs();
  sampler->Update();
  const double ms = NowMs() - t0;
  vtkImageData* image = sampler->GetOutput();
  if (errors.Count || image->GetNumberOfPoints() == 0)
  {
    return 1;
  }
  if (!WriteImageData(image, o.Out, errors))
  {
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  std::cout << "sdftrace: wrote " << o.Out << " (" << dims[0] << "x" << dims[1] << "x" << dims[2]
            << " points, " << std::fixed << std::setprecision(1) << ms << " ms";
  if (o.Band > 0.0)
  {
    std::cout << ", narrow band " << o.Band << ": " << sampler->GetNumberOfSkippedBlocks() << " of "
              << sampler->GetNumberOfBlocks() << " blocks skipped";
  }
  std::cout << ")\n";
  return 0;
}

//------------------------------------------------------------------------------
int SampleCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseSampleOptions, RunSample);
}

//------------------------------------------------------------------------------
// `mesh` once its options are read.
static int RunMesh(MeshOptions& o)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadGridScene(o);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkSmartPointer<vtkSDFMesher> mesher = MakeGridFilter<vtkSDFMesher>(scene, o, errors);
  mesher->SetIsoValue(o.Iso);
  mesher->SetSparse(o.Sparse);
  mesher->SetComputeNormals(o.Normals);
  const double t0 = NowMs();
  mesher->Update();
  const double ms = NowMs() - t0;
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
  if (!WriteMesh(mesh, o.Out, errors))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << o.Out << " (" << mesh->GetNumberOfPolys() << " triangles, "
            << mesh->GetNumberOfPoints() << " points, " << (o.Sparse ? "sparse" : "dense") << ", "
            << std::fixed << std::setprecision(1) << ms << " ms)\n";
  return 0;
}

//------------------------------------------------------------------------------
int MeshCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseMeshOptions, RunMesh);
}
