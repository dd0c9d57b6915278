// sdftraceVdbCommands.cxx -- the OpenVDB sub-commands of the sdftrace tool.
//
//   sdftrace vdb [SCENE.json] --voxel-size h [--half-width 3] [--name NAME]
//                [--compression none|zip|blosc] [--time T] --out f.vdb
//   sdftrace vdb-import f.vdb [--grid NAME] --out f.vti
//
// `vdb` writes the scene's SDF (the embedded default scene without SCENE.json) as a
// narrow-band level set (vtkSDFOpenVDBWriter); `vdb-import` converts a level-set grid
// to a .vti image of distances (vtkSDFOpenVDBReader). Outputs are written to a
// temporary name and renamed; every error exits non-zero with a message.
//
// Needs SDFTrace::Filters built with OpenVDB (SDFTRACE_HAVE_OPENVDB); without it both
// commands say so and fail.
#include "sdftraceCommands.h"
#include "sdftraceIO.h"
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
#include "vtkXMLImageDataWriter.h"

#ifdef SDFTRACE_HAVE_OPENVDB
#include "vtkSDFOpenVDBReader.h"
#include "vtkSDFOpenVDBWriter.h"
#endif

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <unistd.h>

#ifdef SDFTRACE_HAVE_OPENVDB
namespace
{
using namespace sdftrace_cli;

int VdbUsage(const char* message)
{
  if (message)
  {
    std::cerr << "sdftrace: " << message << "\n";
  }
  std::cerr << "usage: sdftrace vdb [SCENE.json] --voxel-size h [--half-width 3] [--name NAME]\n"
               "                    [--compression none|zip|blosc] [--time T] --out f.vdb\n"
               "       sdftrace vdb-import f.vdb [--grid NAME] --out f.vti\n";
  return 2;
}

}

//------------------------------------------------------------------------------
int VdbCommand(int argc, char** argv)
{
  std::string scenePath;
  std::string out;
  std::string name = "sdf";
  double voxelSize = 0.0;
  double halfWidth = 3.0;
  double time = 0.0;
  bool haveTime = false;
  int compression = -1; // the writer's default (blosc when available)
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--voxel-size" && hasValue)
    {
      if (!ParseNumber(argv[++i], voxelSize) || !(voxelSize > 0.0))
      {
        return VdbUsage("--voxel-size needs a positive number");
      }
    }
    else if (a == "--half-width" && hasValue)
    {
      if (!ParseNumber(argv[++i], halfWidth) || !(halfWidth > 1.0))
      {
        return VdbUsage("--half-width needs a number of voxels above 1");
      }
    }
    else if (a == "--name" && hasValue)
    {
      name = argv[++i];
      if (name.empty())
      {
        return VdbUsage("--name needs a non-empty grid name");
      }
    }
    else if (a == "--compression" && hasValue)
    {
      const std::string c = argv[++i];
      compression = c == "none" ? vtkSDFOpenVDBWriter::NONE
        : c == "zip"            ? vtkSDFOpenVDBWriter::ZIP
        : c == "blosc"          ? vtkSDFOpenVDBWriter::BLOSC
                                : -2;
      if (compression == -2)
      {
        return VdbUsage("--compression is none, zip or blosc");
      }
    }
    else if (a == "--time" && hasValue)
    {
      if (!ParseNumber(argv[++i], time))
      {
        return VdbUsage("--time needs a number");
      }
      haveTime = true;
    }
    else if (a == "--out" && hasValue)
    {
      out = argv[++i];
    }
    else if (!a.empty() && a[0] != '-' && scenePath.empty())
    {
      scenePath = a;
    }
    else
    {
      return VdbUsage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  if (!(voxelSize > 0.0))
  {
    return VdbUsage("vdb needs --voxel-size");
  }
  if (out.empty())
  {
    return VdbUsage("vdb needs --out f.vdb");
  }

  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(scenePath);
  if (!scene)
  {
    return 1;
  }

  ErrorCounter errors;
  vtkNew<vtkSDFOpenVDBWriter> writer;
  errors.Watch(writer);
  errors.Watch(scene->GetSDF());
  writer->SetSDF(scene->GetSDF());
  writer->SetTime(haveTime ? time : scene->GetTime());
  writer->SetVoxelSize(voxelSize);
  writer->SetHalfWidth(halfWidth);
  writer->SetGridName(name.c_str());
  if (compression >= 0)
  {
    writer->SetCompression(compression);
  }
  writer->SetFileName(out.c_str());
  if (!writer->Write() || errors.Count)
  {
    return 1;
  }
  std::cout << "sdftrace: wrote " << out << " (grid '" << name << "', "
            << writer->GetActiveVoxelCount() << " active voxels in " << writer->GetLeafCount()
            << " leaves, voxel size " << voxelSize << ", built in " << writer->GetBuildTime()
            << " s)\n";
  return 0;
}

//------------------------------------------------------------------------------
int VdbImportCommand(int argc, char** argv)
{
  std::string in;
  std::string out;
  std::string grid;
  for (int i = 0; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool hasValue = i + 1 < argc;
    if (a == "--grid" && hasValue)
    {
      grid = argv[++i];
    }
    else if (a == "--out" && hasValue)
    {
      out = argv[++i];
    }
    else if (!a.empty() && a[0] != '-' && in.empty())
    {
      in = a;
    }
    else
    {
      return VdbUsage(("unknown or incomplete option '" + a + "'").c_str());
    }
  }
  if (in.empty())
  {
    return VdbUsage("vdb-import needs a .vdb file");
  }
  if (out.empty())
  {
    return VdbUsage("vdb-import needs --out f.vti");
  }

  ErrorCounter errors;
  vtkNew<vtkSDFOpenVDBReader> reader;
  errors.Watch(reader);
  // The pipeline's own "returned failure" message would only repeat the reader's.
  vtkNew<vtkCallbackCommand> quiet;
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  reader->SetFileName(in.c_str());
  reader->SetGridName(grid.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (errors.Count || !image || image->GetNumberOfPoints() == 0)
  {
    if (!errors.Count)
    {
      std::cerr << "sdftrace: " << in << ": nothing read\n";
    }
    return 1;
  }

  // Through a temporary file beside the target and a rename, as for every output.
  const std::string temp = out + ".tmp" + std::to_string(static_cast<long>(getpid()));
  vtkNew<vtkXMLImageDataWriter> writer;
  errors.Watch(writer);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, quiet);
  writer->SetInputData(image);
  writer->SetFileName(temp.c_str());
  // Inline base64 data: ParaView 5.11's reader misparses some appended blocks.
  writer->SetDataModeToBinary();
  const int ok = writer->Write();
  if (!ok || errors.Count || std::rename(temp.c_str(), out.c_str()) != 0)
  {
    std::remove(temp.c_str());
    std::cerr << "sdftrace: cannot write '" << out << "'\n";
    return 1;
  }
  int dims[3];
  image->GetDimensions(dims);
  std::cout << "sdftrace: wrote " << out << " (grid '" << reader->GetReadGridName() << "', "
            << dims[0] << " x " << dims[1] << " x " << dims[2] << " points)\n";
  return 0;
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
