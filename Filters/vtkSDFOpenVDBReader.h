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
 * The whole file is read (every grid, delayed loading off) through a stream that stops
 * at the first short read, so a truncated file is an error at once. The image must fit
 * in memory (MemoryLimit, else the available memory), checked before it is allocated.
 *
 * Bad input (missing, truncated or corrupt file, unknown grid name, a grid that is not a
 * float level set, a rotated transform, an image too large) is a VTK error and an empty
 * output; OpenVDB's exceptions never escape, and their messages are cut to an excerpt.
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

  ///@{
  /**
   * The most memory the image may take, in MiB; 0 (the default): the available memory.
   * A grid whose dense image needs more is refused before anything is allocated.
   */
  vtkSetMacro(MemoryLimit, double);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  /** Whether the file starts as a .vdb file does (its magic number only). */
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
  double MemoryLimit = 0.0;

private:
  vtkSDFOpenVDBReader(const vtkSDFOpenVDBReader&) = delete;
  void operator=(const vtkSDFOpenVDBReader&) = delete;

  /** Reads the grid (when FileName or GridName changed); false with an error. */
  bool ReadGrid();
  /** Whether the dense image of dims voxels fits in memory; false with an error. */
  bool CheckImageSize(const int dims[3], const std::string& name);

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
