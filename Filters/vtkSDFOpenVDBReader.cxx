#include "vtkSDFOpenVDBReader.h"

#include "vtkSDFFieldData.h"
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

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>

#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkSDFOpenVDBReader);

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
  openvdb::initialize();
  try
  {
    openvdb::io::File file(fileName);
    file.open(false);
    file.close();
    return true;
  }
  catch (const std::exception&)
  {
    return false;
  }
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
    openvdb::io::File vdb(file);
    vdb.open(false);
    std::string all;
    for (auto it = vdb.beginName(); it != vdb.endName(); ++it)
    {
      this->GridNames->InsertNextValue(it.gridName());
      all += (all.empty() ? "" : ", ") + it.gridName();
    }
    if (name.empty())
    {
      // The first level set: only the grids' metadata is needed to choose.
      openvdb::GridPtrVecPtr grids = vdb.readAllGridMetadata();
      for (const auto& g : *grids)
      {
        if (g->getGridClass() == openvdb::GRID_LEVEL_SET)
        {
          name = g->getName();
          break;
        }
      }
      if (name.empty())
      {
        vtkErrorMacro(<< file << " holds no level-set grid (grids: " << (all.empty() ? "none" : all)
                      << ")");
        this->ErrorCode = vtkErrorCode::FileFormatError;
        return false;
      }
    }
    else if (!vdb.hasGrid(name))
    {
      vtkErrorMacro(<< file << " has no grid named '" << name
                    << "' (grids: " << (all.empty() ? "none" : all) << ")");
      this->ErrorCode = vtkErrorCode::FileFormatError;
      return false;
    }
    base = vdb.readGrid(name);
    vdb.close();
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< "Cannot read " << file << ": " << e.what());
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
  // An image has axis-aligned voxels: accept scale and translation only.
  const openvdb::math::Transform& xform = grid->transform();
  const openvdb::math::Mat4d m = xform.baseMap()->getAffineMap()->getMat4();
  bool axisAligned = xform.isLinear();
  for (int r = 0; r < 3 && axisAligned; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      axisAligned = axisAligned && (r == c ? m(r, c) > 0.0 : m(r, c) == 0.0);
    }
  }
  if (!axisAligned)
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
  if (!distance->Allocate(n))
  {
    vtkErrorMacro(<< "Cannot allocate " << n << " voxels for grid '" << this->ReadGridName << "'");
    return 0;
  }
  distance->SetNumberOfTuples(n);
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
  if (this->SDF->WriteFieldArrays(output->GetFieldData()))
  {
    vtkNew<vtkStringArray> sdf;
    sdf->SetName(vtkSDFFieldData::GetSDFArrayName());
    sdf->InsertNextValue(vtkSDFSceneIO::WriteNode(this->SDF));
    output->GetFieldData()->AddArray(sdf);
  }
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
  os << indent << "SDF: " << (this->SDFValid ? "valid" : "none") << "\n";
}
