// sdftraceVdbCommands.cxx -- the OpenVDB sub-commands of the sdftrace tool.
//
// `vdb` writes the scene's SDF (the embedded default scene without SCENE.json) as a
// narrow-band level set (vtkSDFOpenVDBWriter); `vdb-import` converts a level-set grid
// to a .vti image of distances (vtkSDFOpenVDBReader). Outputs are written to a
// temporary name, checked to the last byte and renamed (sdftraceIO.h); every error
// exits non-zero with a message. `sdftrace vdb --help` and `sdftrace vdb-import --help`
// list the options.
//
// Needs SDFTrace::Filters built with OpenVDB (SDFTRACE_HAVE_OPENVDB); without it both
// commands say so and fail.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
#include "sdftraceOptionParser.h"
#include "sdftraceScene.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFNode.h"
#include "vtkSDFScene.h"
#include "vtkSmartPointer.h"

#ifdef SDFTRACE_HAVE_OPENVDB
#include "vtkSDFOpenVDBReader.h"
#include "vtkSDFOpenVDBWriter.h"
#endif

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#ifdef SDFTRACE_HAVE_OPENVDB
namespace
{
using namespace sdftrace_cli;

struct VdbOptions
{
  std::string Scene;
  std::string Out;
  std::string Name = "sdf";
  double VoxelSize = 0.0;
  double HalfWidth = 3.0;
  bool HaveTime = false;
  double Time = 0.0;
  bool HaveCompression = false;
  int Compression = 0; // index in --compression's choices
};

bool ParseVdbOptions(int argc, char** argv, VdbOptions& o, int& status)
{
  OptionParser p("vdb",
    "Writes the scene's SDF as an OpenVDB narrow-band level set (vtkSDFOpenVDBWriter): a "
    "float grid of class level set, its voxels within the half width of the surface.");
  p.Positional("SCENE.json", &o.Scene, "the scene (default: the embedded default scene)");
  p.Number("--voxel-size", "H", &o.VoxelSize, "voxel edge length (scene units)")
    .Positive()
    .Required();
  p.Number("--half-width", "W", &o.HalfWidth, "narrow-band half width in voxels (default 3)")
    .Above(1.0);
  p.String("--name", "NAME", &o.Name, "the grid's name (default sdf)").NonEmpty();
  p.Choice("--compression", { "none", "zip", "blosc" }, &o.Compression,
     "file compression (default: blosc when OpenVDB has it)")
    .Seen(&o.HaveCompression);
  p.Number("--time", "T", &o.Time, "scene time (default: the scene's)").Seen(&o.HaveTime);
  p.String("--out", "f.vdb", &o.Out, "the file written").Required().NonEmpty();
  if (!p.Parse(argc, argv, status))
  {
    return false;
  }
  if (Extension(o.Out) != ".vdb")
  {
    status = p.Fail("vdb writes OpenVDB files: --out must end in .vdb");
    return false;
  }
  return true;
}

struct VdbImportOptions
{
  std::string In;
  std::string Out;
  std::string Grid;
  double MemoryLimit = 0.0;
};

bool ParseVdbImportOptions(int argc, char** argv, VdbImportOptions& o, int& status)
{
  OptionParser p("vdb-import",
    "Reads a level-set grid of a .vdb file (vtkSDFOpenVDBReader) into a VTK XML image: point "
    "array Distance over the grid's active bounding box.");
  p.Positional("f.vdb", &o.In, "the OpenVDB file").Required();
  p.String("--grid", "NAME", &o.Grid, "the grid read (default: the first level set)");
  p.Number("--memory-limit", "MIB", &o.MemoryLimit,
     "refuse images needing more memory (default: the available physical memory)")
    .Positive();
  p.String("--out", "f.vti", &o.Out, "the image written").Required().NonEmpty();
  if (!p.Parse(argc, argv, status))
  {
    return false;
  }
  if (Extension(o.Out) != ".vti")
  {
    status = p.Fail("vdb-import writes VTK XML images: --out must end in .vti, not '" +
      Excerpt(Extension(o.Out), 20) + "'");
    return false;
  }
  return true;
}
}

//------------------------------------------------------------------------------
// `vdb` once its options are read.
static int RunVdb(VdbOptions& o)
{
  static const int compressions[] = { vtkSDFOpenVDBWriter::NONE, vtkSDFOpenVDBWriter::ZIP,
    vtkSDFOpenVDBWriter::BLOSC };

  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(o.Scene);
  if (!scene || !CheckWritable(o.Out))
  {
    return 1;
  }

  ErrorCounter errors;
  vtkNew<vtkSDFOpenVDBWriter> writer;
  errors.Watch(writer);
  errors.Watch(scene->GetSDF());
  writer->SetSDF(scene->GetSDF());
  writer->SetTime(o.HaveTime ? o.Time : scene->GetTime());
  writer->SetVoxelSize(o.VoxelSize);
  writer->SetHalfWidth(o.HalfWidth);
  writer->SetGridName(o.Name.c_str());
  if (o.HaveCompression)
  {
    writer->SetCompression(compressions[o.Compression]);
  }
  // The bytes come back in memory (a narrow band is small) and go through the same
  // checked, signal-safe atomic write as every other output.
  writer->WriteToOutputStringOn();
  if (!writer->Write() || errors.Count)
  {
    return 1;
  }
  const std::string& bytes = writer->GetOutputString();
  if (!WriteBytesAtomically(bytes.data(), bytes.size(), o.Out))
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << o.Out << " (grid '" << o.Name << "', "
            << writer->GetActiveVoxelCount() << " active voxels in " << writer->GetLeafCount()
            << " leaves, voxel size " << o.VoxelSize << ", built in " << writer->GetBuildTime()
            << " s)\n";
  return 0;
}

//------------------------------------------------------------------------------
int VdbCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseVdbOptions, RunVdb);
}

//------------------------------------------------------------------------------
// `vdb-import` once its options are read.
static int RunVdbImport(VdbImportOptions& o)
{
  if (!CheckWritable(o.Out))
  {
    return 1;
  }
  ErrorCounter errors;
  errors.Rename("MemoryLimit", "--memory-limit");
  vtkNew<vtkSDFOpenVDBReader> reader;
  errors.WatchAlgorithm(reader);
  reader->SetFileName(o.In.c_str());
  reader->SetGridName(o.Grid.c_str());
  reader->SetMemoryLimit(o.MemoryLimit);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (errors.Count || !image || image->GetNumberOfPoints() == 0)
  {
    if (!errors.Count)
    {
      std::cerr << "sdftrace: " << o.In << ": nothing read\n";
    }
    return 1;
  }

  if (!WriteImageData(image, o.Out, errors))
  {
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  std::cout << "sdftrace: wrote " << o.Out << " (grid '" << reader->GetReadGridName() << "', "
            << dims[0] << " x " << dims[1] << " x " << dims[2] << " points)\n";
  return 0;
}

//------------------------------------------------------------------------------
int VdbImportCommand(int argc, char** argv)
{
  return RunWithOptions(argc, argv, ParseVdbImportOptions, RunVdbImport);
}

#else
//------------------------------------------------------------------------------
int VdbCommand(int, char**)
{
  std::cerr << "sdftrace: vdb: this build has no OpenVDB support\n";
  return 1;
}

int VdbImportCommand(int, char**)
{
  std::cerr << "sdftrace: vdb-import: this build has no OpenVDB support\n";
  return 1;
}
#endif
