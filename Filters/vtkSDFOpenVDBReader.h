/**
 * @class   vtkSDFOpenVDBReader
 * @brief   Reads an OpenVDB level set (.vdb) into a vtkImageData of distances and an
 *          SDF node (vtkSDFGrid) that the mapper sphere-traces.
 *
 * Input: FileName, a .vdb file; GridName picks the grid (empty, the default: the first
 * grid of class level set). The grid must be an openvdb::FloatGrid of class
 * GRID_LEVEL_SET with an axis-aligned linear transform.
 *
 * Output: a vtkImageData over the grid's active voxel bounding box, one point per voxel
 * centre, in world coordinates (origin = world position of the box's first voxel,
 * spacing = voxel size), with the float point scalars "Distance": the voxel values
 * inside the narrow band and -/+ the background outside it. Field data: "GridName",
 * "LevelSetBackground" (the grid's background), "VoxelSize" and, when the file came from
 * vtkSDFOpenVDBWriter, "SDFScene" (the original tree as JSON). GetSDF() is a vtkSDFGrid
 * over the output, valid after Update().
 *
 * Bad input (missing or corrupt file, unknown grid name, a grid that is not a float
 * level set, a rotated transform) is a VTK error and an empty output; OpenVDB's
 * exceptions never escape.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFOpenVDBReader> r;
 * r->SetFileName("sphere.vdb");
 * r->Update();                 // r->GetOutput(): the distances
 * mapper->SetSDF(r->GetSDF()); // sphere tracing of the level set
 * @endcode
 * CLI: `sdftrace vdb-import f.vdb [--grid NAME] --out f.vti`.
 * Tests: Testing/Filters/TestSDFOpenVDBReader.cxx, TestSDFOpenVDBRender.cxx
 */
#ifndef vtkSDFOpenVDBReader_h
#define vtkSDFOpenVDBReader_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkImageAlgorithm.h"

#include <memory> // std::unique_ptr
#include <string> // std::string

class vtkSDFGrid;
class vtkStringArray;

class SDFTRACEFILTERS_EXPORT vtkSDFOpenVDBReader : public vtkImageAlgorithm
{
public:
  static vtkSDFOpenVDBReader* New();
  vtkTypeMacro(vtkSDFOpenVDBReader, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The .vdb file. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** The grid to read; empty (the default) means the first level set in the file. */
  vtkSetStdStringFromCharMacro(GridName);
  vtkGetCharFromStdStringMacro(GridName);
  ///@}

  /** Names of every grid in the file, after UpdateInformation(). */
  vtkStringArray* GetGridNames();

  /** Name of the grid actually read (after UpdateInformation()). */
  const char* GetReadGridName() { return this->ReadGridName.c_str(); }

  /** The level set's background value (after UpdateInformation()). */
  vtkGetMacro(Background, double);

  /** An SDF node over the output image (after Update(); nullptr before or on error). */
  vtkSDFGrid* GetSDF();

  /** Whether the file can be opened as a .vdb file (its header only). */
  static bool CanReadFile(const char* fileName);

protected:
  vtkSDFOpenVDBReader();
  ~vtkSDFOpenVDBReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  std::string GridName;
  std::string ReadGridName;
  double Background = 0.0;
  vtkStringArray* GridNames = nullptr;
  vtkSDFGrid* SDF = nullptr;
  bool SDFValid = false;

private:
  vtkSDFOpenVDBReader(const vtkSDFOpenVDBReader&) = delete;
  void operator=(const vtkSDFOpenVDBReader&) = delete;

  /** Reads the grid (when FileName or GridName changed); false with an error. */
  bool ReadGrid();

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
