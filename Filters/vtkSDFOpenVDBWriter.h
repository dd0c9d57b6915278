/**
 * @class   vtkSDFOpenVDBWriter
 * @brief   Writes an SDF node tree as an OpenVDB narrow-band level set (.vdb).
 *
 * Input: SetSDF(node), evaluated at Time, or else, on the optional input port 0, any data
 * object carrying an SDF in its field data (vtkSDFFieldData, e.g. the SDF sources'
 * output), evaluated at the time it carries ("SDFTime", the time the pipeline asked the
 * input for). A vtkWriter: Write()
 * (with SetSDF() no input is needed), errors are VTK errors and Write() returns 0.
 * Output: FileName, a .vdb file holding one
 * openvdb::FloatGrid of class GRID_LEVEL_SET named GridName, whose active voxels are
 * those with |d| < HalfWidth * VoxelSize (the rule of
 * openvdb::tools::createLevelSetSphere) and whose other values are -/+ the background
 * HalfWidth * VoxelSize, by sign. The transform is a linear one with the voxel size:
 * voxel (i, j, k) is centred at world (i, j, k) * VoxelSize, i.e. VTK world
 * coordinates. Grid metadata: "sdftrace:scene" (the tree as JSON, vtkSDFSceneIO),
 * "sdftrace:lipschitz", "sdftrace:time", "sdftrace:half_width".
 *
 * The band is built leaf by leaf (8^3 voxels) in parallel over the SDF's bounds (or
 * Region) padded by the band; a leaf whose centre value proves it empty
 * (|d| / L > leaf half-diagonal + band) is never sampled. OpenVDB's own
 * tools::signedFloodFill then gives the inactive tiles their sign, and
 * tools::pruneLevelSet collapses uniform nodes. The file is written to a temporary
 * name beside FileName, checked (every write, the flush, fsync and close) and renamed,
 * so a failed write (a full disk, a file-size limit) is an error that leaves no partial
 * file and an old FileName intact. With WriteToOutputString on, the file's bytes go to
 * GetOutputString() instead (for callers that write the file themselves).
 *
 * The work is done in phases (CheckSettings, ComputeRegion, PlaceBand, BuildLeaves,
 * GatherLeaves, FinishGrid, WriteGrid) on the state of one write (Band).
 *
 * Processes: with a Controller of N > 1 processes, Write() is collective. Process r
 * builds the leaves of the r-th of N slabs (along z) of the candidate leaves; process 0
 * gathers them, flood-fills, prunes and writes FileName; every process returns process
 * 0's status and statistics. A leaf depends only on its origin and the SDF, so the file
 * equals a one-process file exactly. All processes must call Write() with the same
 * settings. Before the first collective step the processes agree that each of them has
 * its SDF and a valid band: where one has not (say its input failed to read the scene,
 * so that the pipeline never asked this writer for data there), every process returns 0
 * with an error naming that process, and none waits for it. Call Write() on every
 * process: Update() alone cannot take part for a process whose input failed. The default
 * Controller is vtkMultiProcessController::GetGlobalController(), as for VTK's parallel XML writers
 * (null, this process alone, in a program that runs no controller); SetController(nullptr) writes
 * from this process alone.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFOpenVDBWriter> w;
 * w->SetSDF(scene);
 * w->SetVoxelSize(2.0 / 256);
 * w->SetFileName("scene.vdb");
 * if (!w->Write()) { ... } // errors also go to vtkErrorMacro
 * @endcode
 * CLI: `sdftrace vdb [SCENE.json] --voxel-size h --out f.vdb`. ParaView: the writer
 * "SDF OpenVDB Level Set" (Plugin/ParaView/SDFTrace/SDFOpenVDB.xml).
 * Tests: Testing/Filters/TestSDFOpenVDBWriter.cxx
 */
#ifndef vtkSDFOpenVDBWriter_h
#define vtkSDFOpenVDBWriter_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkSmartPointer.h"       // vtkSmartPointer
#include "vtkWriter.h"

#include <string> // std::string

class vtkMultiProcessController;
class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFOpenVDBWriter : public vtkWriter
{
public:
  static vtkSDFOpenVDBWriter* New();
  vtkTypeMacro(vtkSDFOpenVDBWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** File compression (OpenVDB's io::COMPRESS_* with the active-mask scheme). */
  enum CompressionModes
  {
    NONE = 0,
    ZIP = 1,
    BLOSC = 2
  };

  ///@{
  /** The SDF to write (takes precedence over the input). */
  virtual void SetSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /** Output file (.vdb). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Write the file's bytes to OutputString instead of FileName (default off). */
  vtkSetMacro(WriteToOutputString, bool);
  vtkGetMacro(WriteToOutputString, bool);
  vtkBooleanMacro(WriteToOutputString, bool);
  const std::string& GetOutputString() const { return this->OutputString; }
  ///@}

  ///@{
  /**
   * Edge of a voxel in world units; must be set (> 0), and small enough that the voxel
   * coordinates and the band's background value are finite floats.
   */
  vtkSetMacro(VoxelSize, double);
  vtkGetMacro(VoxelSize, double);
  ///@}

  ///@{
  /** Half width of the narrow band in voxels (default 3, more than 1). */
  vtkSetMacro(HalfWidth, double);
  vtkGetMacro(HalfWidth, double);
  ///@}

  ///@{
  /** Name of the grid in the file (default "sdf"). */
  vtkSetStdStringFromCharMacro(GridName);
  vtkGetCharFromStdStringMacro(GridName);
  ///@}

  ///@{
  /** Time at which SetSDF()'s time-dependent parameters are evaluated (default 0). */
  vtkSetMacro(Time, double);
  vtkGetMacro(Time, double);
  ///@}

  ///@{
  /**
   * Compression (CompressionModes); default BLOSC when this OpenVDB has it, else ZIP.
   * The voxel values are always stored with OpenVDB's active-mask scheme (inactive
   * values as the sign of the background); note that OpenVDB never zips level sets
   * (io::Archive drops COMPRESS_ZIP for them), so ZIP writes what NONE does. BLOSC
   * fails when OpenVDB lacks it.
   */
  vtkSetClampMacro(Compression, int, NONE, BLOSC);
  vtkGetMacro(Compression, int);
  void SetCompressionToNone() { this->SetCompression(NONE); }
  void SetCompressionToZip() { this->SetCompression(ZIP); }
  void SetCompressionToBlosc() { this->SetCompression(BLOSC); }
  /** Whether this OpenVDB was built with Blosc. */
  static bool IsBloscAvailable();
  ///@}

  ///@{
  /**
   * Region to voxelize (world box); empty (the default) means the SDF's bounds. Needed
   * for unbounded SDFs; it also limits bounded ones. It is padded by the band.
   */
  vtkSetVector6Macro(Region, double);
  vtkGetVector6Macro(Region, double);
  ///@}

  ///@{
  /**
   * Largest number of leaf nodes (8^3 voxels) the region may span before Write()
   * refuses, so a tiny voxel size is an error rather than an exhausted memory
   * (default 1e8 leaves, i.e. about 5e10 voxels of bounding box).
   */
  vtkSetMacro(MaximumCandidateLeaves, double);
  vtkGetMacro(MaximumCandidateLeaves, double);
  ///@}

  ///@{
  /**
   * Processes that share the work (see above; default: the global controller); null or
   * one process means this process builds the whole grid.
   */
  virtual void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /** Builds the grid and writes the file; 1 on success, 0 (with an error) on failure. */
  int Write() override;

  /** Includes the SDF's modification time. */
  vtkMTimeType GetMTime() override;

  ///@{
  /** Statistics of the last successful Write(). */
  vtkGetMacro(ActiveVoxelCount, vtkIdType);
  vtkGetMacro(LeafCount, vtkIdType);
  /** Leaves this process built (LeafCount, before pruning, with one process). */
  vtkGetMacro(LocalLeafCount, vtkIdType);
  /** Leaves whose centre value ruled them out without sampling. */
  vtkGetMacro(SkippedLeafCount, vtkIdType);
  /** Seconds spent building the grid (sampling, flood fill, pruning), not writing. */
  vtkGetMacro(BuildTime, double);
  ///@}

protected:
  vtkSDFOpenVDBWriter();
  ~vtkSDFOpenVDBWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  void WriteData() override;

  vtkSDFNode* SDF = nullptr;
  char* FileName = nullptr;
  double VoxelSize = 0.0;
  double HalfWidth = 3.0;
  std::string GridName = "sdf";
  double Time = 0.0;
  int Compression = ZIP; // BLOSC when available (constructor)
  double Region[6] = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  double MaximumCandidateLeaves = 1e8;
  vtkMultiProcessController* Controller = nullptr;
  bool WriteToOutputString = false;
  std::string OutputString;

  vtkIdType ActiveVoxelCount = 0;
  vtkIdType LeafCount = 0;
  vtkIdType LocalLeafCount = 0;
  vtkIdType SkippedLeafCount = 0;
  double BuildTime = 0.0;

private:
  vtkSDFOpenVDBWriter(const vtkSDFOpenVDBWriter&) = delete;
  void operator=(const vtkSDFOpenVDBWriter&) = delete;

  // The state of one write: the SDF, the leaf layout, the leaves and the grid.
  struct Band;
  bool CheckSettings();
  bool ComputeRegion(Band& band, double bounds[6]);
  bool PlaceBand(const double bounds[6], Band& band);
  // Collective with several processes: true when ready is true on every process.
  bool AllProcessesReady(bool ready);
  bool BuildLeaves(Band& band);
  bool GatherLeaves(Band& band);
  bool FinishGrid(Band& band);
  bool WriteGrid(Band& band);

  vtkSmartPointer<vtkSDFNode> WriteNode; // the SDF of the write in progress
  double WriteNodeTime = 0.0;
  int Written = 0;
  bool DataRequested = false; // RequestData() ran in this Write()
};

#endif
