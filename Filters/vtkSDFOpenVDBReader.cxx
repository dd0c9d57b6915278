#include "vtkSDFOpenVDBReader.h"

#include "vtkSDFFieldData.h"
#include "vtkSDFSamplingUtilities.h"
#include "vtkSDFSceneIO.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSDFGrid.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <openvdb/io/Stream.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <new>
#include <sstream>

vtkStandardNewMacro(vtkSDFOpenVDBReader);

namespace
{
/**
 * The file's metadata and every grid, read through an istream that throws on any short
 * read: OpenVDB does not check its reads, so a truncated file otherwise gives strings
 * and counts of whatever followed (gigabytes of garbage, or a hang), not an error.
 */
openvdb::GridPtrVecPtr ReadGrids(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    OPENVDB_THROW(openvdb::IoError, "cannot open it: " << std::strerror(errno));
  }
  in.exceptions(std::ios::failbit | std::ios::badbit);
  try
  {
    openvdb::io::Stream stream(in, /*delayLoad=*/false);
    openvdb::GridPtrVecPtr grids = stream.getGrids();
    if (!grids)
    {
      OPENVDB_THROW(openvdb::IoError, "not an OpenVDB file");
    }
    return grids;
  }
  catch (const std::exception&)
  {
    // The stream's own exception (its type differs between libstdc++'s ABIs, so it is
    // recognised by the stream's state) or OpenVDB's on the data read before.
    if (in.rdstate() != std::ios::goodbit)
    {
      OPENVDB_THROW(openvdb::IoError, "the file is truncated or corrupt (it ends too early)");
    }
    throw;
  }
}

/** An image has axis-aligned voxels: a transform of scale and translation only. */
bool IsAxisAligned(const openvdb::math::Transform& xform)
{
  const openvdb::math::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
  bool axisAligned = xform.isLinear();
  for (int r = 0; r < 3 && axisAligned; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      axisAligned = axisAligned && (r == c ? m(r, c) > 0.0 : m(r, c) == 0.0);
    }
  }
  return axisAligned;
}

/** An exception's message cut to an excerpt: a corrupt file's strings may be huge. */
std::string Excerpt(const char* what)
{
  std::string s = what ? what : "unknown error";
  const size_t keep = 300;
  if (s.size() > keep)
  {
    s = s.substr(0, keep) + "... (" + std::to_string(s.size() - keep) + " more characters)";
  }
  return s;
}
}

struct vtkSDFOpenVDBReader::Internals
{
  openvdb::FloatGrid::Ptr Grid;
  openvdb::CoordBBox Box;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  std::string Scene;
  // What the cached grid was read from, and when.
  std::string File;
  std::string Name;
  vtkTimeStamp ReadTime;
};

//------------------------------------------------------------------------------
vtkSDFOpenVDBReader::vtkSDFOpenVDBReader()
  : Internal(new Internals)
{
  openvdb::initialize();
  this->SetNumberOfInputPorts(0);
  this->GridNames = vtkStringArray::New();
  this->SDF = vtkSDFGrid::New();
}

vtkSDFOpenVDBReader::~vtkSDFOpenVDBReader()
{
  this->SetFileName(nullptr);
  this->GridNames->Delete();
  this->SDF->Delete();
}

vtkStringArray* vtkSDFOpenVDBReader::GetGridNames()
{
  return this->GridNames;
}

vtkSDFGrid* vtkSDFOpenVDBReader::GetSDF()
{
  return this->SDFValid ? this->SDF : nullptr;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  // OpenVDB files start with a 64-bit magic number; reading more would read the file.
  std::ifstream in(fileName, std::ios::binary);
  int64_t magic = 0;
  return in.read(reinterpret_cast<char*>(&magic), sizeof(magic)) &&
    magic == static_cast<int64_t>(openvdb::OPENVDB_MAGIC);
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBReader::ReadGrid()
{
  Internals& in = *this->Internal;
  // The error code is set directly: SetErrorCode() would modify the reader (and so
  // invalidate this cache and the pipeline's) from inside a request.
  const std::string file = this->FileName ? this->FileName : "";
  if (in.Grid && in.File == file && in.Name == this->GridName && in.ReadTime > this->GetMTime())
  {
    return true;
  }
  in.Grid.reset();
  this->GridNames->Initialize();
  this->ReadGridName.clear();
  if (file.empty())
  {
    vtkErrorMacro(<< "No file name: call SetFileName()");
    this->ErrorCode = vtkErrorCode::NoFileNameError;
    return false;
  }
  std::string name = this->GridName;
  openvdb::GridBase::Ptr base;
  try
  {
    openvdb::GridPtrVecPtr grids = ReadGrids(file);
    std::string all;
    for (const auto& g : *grids)
    {
      this->GridNames->InsertNextValue(g->getName());
      all += (all.empty() ? "" : ", ") + g->getName();
      // The named grid, or without a name the first level set.
      if (!base &&
        (name.empty() ? g->getGridClass() == openvdb::GRID_LEVEL_SET : g->getName() == name))
      {
        base = g;
      }
    }
    all = Excerpt(all.c_str());
    if (!base && name.empty())
    {
      vtkErrorMacro(<< file << " holds no level-set grid (grids: " << (all.empty() ? "none" : all)
                    << ")");
      this->ErrorCode = vtkErrorCode::FileFormatError;
      return false;
    }
    if (!base)
    {
      vtkErrorMacro(<< file << " has no grid named '" << Excerpt(name.c_str())
                    << "' (grids: " << (all.empty() ? "none" : all) << ")");
      this->ErrorCode = vtkErrorCode::FileFormatError;
      return false;
    }
    name = base->getName();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Cannot read " << file << ": " << Excerpt(e.what()));
    this->ErrorCode = vtkErrorCode::CannotOpenFileError;
    return false;
  }
  if (!base)
  {
    vtkErrorMacro(<< "Cannot read grid '" << name << "' of " << file);
    this->ErrorCode = vtkErrorCode::FileFormatError;
    return false;
  }
  openvdb::FloatGrid::Ptr grid = openvdb::gridPtrCast<openvdb::FloatGrid>(base);
  if (!grid)
  {
    vtkErrorMacro(<< "Grid '" << name << "' of " << file << " is of type " << base->type()
                  << ", not a float level set");
    this->ErrorCode = vtkErrorCode::FileFormatError;
    return false;
  }
  if (grid->getGridClass() != openvdb::GRID_LEVEL_SET)
  {
    vtkErrorMacro(<< "Grid '" << name << "' of " << file << " is of class "
                  << openvdb::GridBase::gridClassToString(grid->getGridClass())
                  << ", not a level set");
    this->ErrorCode = vtkErrorCode::FileFormatError;
    return false;
  }
  const openvdb::math::Transform& xform = grid->transform();
  if (!IsAxisAligned(xform))
  {
    vtkErrorMacro(<< "Grid '" << name << "' of " << file
                  << " has a rotated, flipped or non-linear transform; only scale and "
                     "translation map to an image");
    this->ErrorCode = vtkErrorCode::FileFormatError;
    return false;
  }
  const openvdb::CoordBBox box = grid->evalActiveVoxelBoundingBox();
  if (box.empty())
  {
    vtkErrorMacro(<< "Grid '" << name << "' of " << file << " has no active voxels");
    this->ErrorCode = vtkErrorCode::FileFormatError;
    return false;
  }
  // Box dimensions beyond the int range wrap to negative numbers: checked as such.
  const openvdb::Coord boxDim = box.dim();
  const int dims[3] = { boxDim[0], boxDim[1], boxDim[2] };
  if (!this->CheckImageSize(dims, name))
  {
    return false;
  }
  const openvdb::Vec3d origin = xform.indexToWorld(box.min());
  const openvdb::Vec3d spacing = xform.voxelSize();
  for (int i = 0; i < 3; ++i)
  {
    in.Origin[i] = origin[i];
    in.Spacing[i] = spacing[i];
  }
  openvdb::StringMetadata::ConstPtr scene =
    grid->getMetadata<openvdb::StringMetadata>("sdftrace:scene");
  in.Scene = scene ? scene->value() : std::string();
  in.Grid = grid;
  in.Box = box;
  in.File = file;
  in.Name = this->GridName;
  in.ReadTime.Modified();
  this->ReadGridName = name;
  this->Background = grid->background();
  this->ErrorCode = vtkErrorCode::NoError;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFOpenVDBReader::CheckImageSize(const int dim[3], const std::string& name)
{
  // The image covers the whole active bounding box densely: two small blobs far apart
  // make a box of billions of voxels from a file of kilobytes.
  const double points = static_cast<double>(dim[0]) * dim[1] * dim[2];
  std::ostringstream what;
  what << "the image of grid '" << Excerpt(name.c_str()) << "' (its active box, " << dim[0] << " x "
       << dim[1] << " x " << dim[2] << " voxels)";
  std::string error;
  if (dim[0] <= 0 || dim[1] <= 0 || dim[2] <= 0)
  {
    error = what.str() + " has more voxels along an axis than an image can index";
  }
  else if (!sdftrace::sampling::CheckMemory(
             points * sizeof(float), this->MemoryLimit, error, what.str()))
  {
    error += "; raise MemoryLimit or read a grid with a smaller active box";
  }
  if (error.empty())
  {
    return true;
  }
  vtkErrorMacro(<< "Cannot read " << this->FileName << ": " << error);
  this->ErrorCode = vtkErrorCode::FileFormatError;
  return false;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (!this->ReadGrid())
  {
    this->SDFValid = false;
    return 0;
  }
  const Internals& in = *this->Internal;
  const openvdb::Coord dim = in.Box.dim();
  int extent[6] = { 0, dim[0] - 1, 0, dim[1] - 1, 0, dim[2] - 1 };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), in.Origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), in.Spacing, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, VTK_FLOAT, 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFOpenVDBReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SDFValid = false;
  vtkImageData* output = vtkImageData::GetData(outputVector);
  output->Initialize();
  if (!this->ReadGrid())
  {
    return 0;
  }
  const Internals& in = *this->Internal;
  const openvdb::Coord dim = in.Box.dim();
  output->SetExtent(0, dim[0] - 1, 0, dim[1] - 1, 0, dim[2] - 1);
  output->SetOrigin(in.Origin);
  output->SetSpacing(in.Spacing);
  const vtkIdType n = static_cast<vtkIdType>(dim[0]) * dim[1] * dim[2];
  vtkNew<vtkFloatArray> distance;
  distance->SetName("Distance");
  bool allocated = false;
  try
  {
    allocated = sdftrace::sampling::AllocateGridArray(distance, n);
  }
  catch (const std::bad_alloc&)
  {
  }
  if (!allocated || distance->GetNumberOfTuples() != n)
  {
    vtkErrorMacro(<< "Cannot allocate " << n << " voxels for grid '" << this->ReadGridName << "'");
    return 0;
  }
  try
  {
    // VTK's point order is x fastest, OpenVDB's LayoutXYZ; copyToDense fills the
    // inactive voxels and tiles with their (signed) background values.
    openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(in.Box, distance->GetPointer(0));
    openvdb::tools::copyToDense(*in.Grid, dense);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Cannot convert grid '" << this->ReadGridName << "': " << e.what());
    return 0;
  }
  output->GetPointData()->SetScalars(distance);

  vtkNew<vtkStringArray> gridName;
  gridName->SetName("GridName");
  gridName->InsertNextValue(this->ReadGridName);
  output->GetFieldData()->AddArray(gridName);
  vtkNew<vtkDoubleArray> background;
  background->SetName("LevelSetBackground");
  background->InsertNextValue(this->Background);
  output->GetFieldData()->AddArray(background);
  vtkNew<vtkDoubleArray> voxelSize;
  voxelSize->SetName("VoxelSize");
  voxelSize->SetNumberOfComponents(3);
  voxelSize->InsertNextTuple(in.Spacing);
  output->GetFieldData()->AddArray(voxelSize);
  if (!in.Scene.empty())
  {
    vtkNew<vtkStringArray> scene;
    scene->SetName("SDFScene");
    scene->InsertNextValue(in.Scene);
    output->GetFieldData()->AddArray(scene);
  }

  // The node samples its own shallow copy: holding the pipeline's output would tie the
  // node's life to the executive's.
  vtkNew<vtkImageData> image;
  image->ShallowCopy(output);
  this->SDF->SetArrayName("Distance");
  this->SDF->SetBackground(this->Background);
  this->SDF->SetImage(image);
  this->SDFValid = true;

  // The image also carries itself as SDF data (vtkSDFFieldData: the grid node's JSON and
  // its field arrays), so that ParaView's "SDF Surface" traces a .vdb import directly and
  // the SDF filters take it as their SDF.
  this->SDF->SetFieldName("SDFGrid0");
  std::string unused;
  vtkSDFFieldData::WriteSDF(this->SDF, output->GetFieldData(), unused);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFOpenVDBReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "GridName: " << (this->GridName.empty() ? "(first level set)" : this->GridName)
     << "\n";
  os << indent << "ReadGridName: " << this->ReadGridName << "\n";
  os << indent << "Background: " << this->Background << "\n";
  os << indent << "GridNames: " << this->GridNames->GetNumberOfValues() << "\n";
  os << indent << "MemoryLimit: " << this->MemoryLimit << "\n";
  os << indent << "SDF: " << (this->SDFValid ? "valid" : "none") << "\n";
}
