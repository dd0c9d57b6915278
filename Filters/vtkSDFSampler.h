/**
 * @class   vtkSDFSampler
 * @brief   Samples an SDF node tree on a regular grid: SDF -> vtkImageData.
 *
 * Input: the SDF, set with SetSDF() (any vtkSDFNode tree, evaluated at its current
 * time), or else, on the optional input port 0, any data object carrying one in its field
 * data (vtkSDFFieldData, e.g. vtkSDFSceneSource's output), evaluated at the request's
 * UPDATE_TIME_STEP, else at its "SDFTime"; SetSDF() wins when both are given. The input
 * is requested whole (every piece needs the whole SDF); an image sampled from the input's
 * SDF carries that SDF's field arrays on, and its time as DATA_TIME_STEP, so the image is
 * still SDF data (ParaView's "SDF Sample", Plugin/ParaView/SDFTrace/SDFFilters.xml).
 * Output: a vtkImageData over ModelBounds (or the SDF's own bounds,
 * padded, when UseSDFBounds is on, the default) with SampleDimensions points, or with
 * the points Spacing apart when Spacing is set; point data "Distance" (float, the
 * scalars) and, with ComputeGradients, "Gradient" (3 floats, the vectors).
 *
 * The grid is cut into blocks of BlockSize^3 points evaluated in parallel with
 * vtkSMPTools through the node's thread-safe float Evaluate() (the tree is Update()d
 * once first). With NarrowBand on, a block whose centre value c satisfies
 * |c| > L * r + W (L: the SDF's Lipschitz constant, r: the block's half-diagonal, W:
 * BandWidth) cannot hold a point with |distance| <= W; it is not evaluated but filled
 * with sign(c) * W. The other values are clamped to [-W, W], so the output equals the
 * dense output clamped to the band exactly, whatever the block layout or the requested
 * extent, while the cost follows the surface's area rather than the volume.
 *
 * The filter produces sub-extents (CAN_PRODUCE_SUB_EXTENT): RequestInformation
 * announces the whole extent, origin and spacing, RequestData computes only the
 * UPDATE_EXTENT, so the output streams (vtkImageDataStreamer) and splits across MPI
 * ranks. A grid whose arrays would exceed MemoryLimit (MiB, when set) or the available
 * physical memory is refused with an error, as are a missing SDF, NaN or non-positive
 * dimensions or spacing, empty bounds and unbounded SDFs without ModelBounds.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFSampler> sampler;
 * sampler->SetSDF(scene->GetSDF());
 * sampler->SetSampleDimensions(128, 128, 128);
 * sampler->NarrowBandOn();
 * vtkNew<vtkXMLImageDataWriter> writer;
 * writer->SetInputConnection(sampler->GetOutputPort());
 * @endcode
 * (Tools/sdftraceSampleCommands.cxx, `sdftrace sample`.)
 */
#ifndef vtkSDFSampler_h
#define vtkSDFSampler_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkImageAlgorithm.h"

class vtkSDFNode;

class SDFTRACEFILTERS_EXPORT vtkSDFSampler : public vtkImageAlgorithm
{
public:
  static vtkSDFSampler* New();
  vtkTypeMacro(vtkSDFSampler, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The SDF to sample (required). */
  virtual void SetSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /**
   * Region sampled. Setting ModelBounds turns UseSDFBounds off. With UseSDFBounds on
   * (the default) the region is the SDF's ComputeBounds() grown on each side by
   * BoundsPadding times the largest side, and by at least two voxels, so that a contour
   * of the grid is closed.
   */
  virtual void SetModelBounds(double x0, double x1, double y0, double y1, double z0, double z1);
  virtual void SetModelBounds(const double bounds[6]);
  vtkGetVector6Macro(ModelBounds, double);
  vtkSetMacro(UseSDFBounds, bool);
  vtkGetMacro(UseSDFBounds, bool);
  vtkBooleanMacro(UseSDFBounds, bool);
  vtkSetMacro(BoundsPadding, double);
  vtkGetMacro(BoundsPadding, double);
  ///@}

  ///@{
  /** Number of points along each axis (default 64^3); used when Spacing is 0. */
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  ///@}

  ///@{
  /**
   * Distance between points (all three positive), or (0, 0, 0) (the default) to use
   * SampleDimensions. With a spacing the grid starts at the region's minimum corner and
   * has enough points to cover it.
   */
  vtkSetVector3Macro(Spacing, double);
  vtkGetVector3Macro(Spacing, double);
  void SetSpacing(double h) { this->SetSpacing(h, h, h); }
  ///@}

  ///@{
  /** Also output "Gradient" (central differences of the SDF at each point). Off by default. */
  vtkSetMacro(ComputeGradients, bool);
  vtkGetMacro(ComputeGradients, bool);
  vtkBooleanMacro(ComputeGradients, bool);
  ///@}

  ///@{
  /**
   * Narrow band: values are exact within [-BandWidth, BandWidth] and clamped to
   * +-BandWidth outside; blocks that provably lie outside the band are not evaluated.
   * BandWidth 0 (the default) means three voxels (the largest spacing). In the band
   * "Gradient" is the SDF's; where the value is clamped it is 0, the gradient of the
   * clamped field.
   */
  vtkSetMacro(NarrowBand, bool);
  vtkGetMacro(NarrowBand, bool);
  vtkBooleanMacro(NarrowBand, bool);
  vtkSetMacro(BandWidth, double);
  vtkGetMacro(BandWidth, double);
  ///@}

  ///@{
  /** Edge length, in points, of the blocks evaluated together (default 8). */
  vtkSetClampMacro(BlockSize, int, 2, 256);
  vtkGetMacro(BlockSize, int);
  ///@}

  ///@{
  /**
   * Largest output the filter allocates, in MiB; 0 (the default) means the available
   * physical memory, which is always an upper limit too.
   */
  vtkSetMacro(MemoryLimit, double);
  vtkGetMacro(MemoryLimit, double);
  ///@}

  ///@{
  /** Blocks of the last execution: all of them, and those skipped by the narrow band. */
  vtkGetMacro(NumberOfBlocks, vtkIdType);
  vtkGetMacro(NumberOfSkippedBlocks, vtkIdType);
  ///@}

  /**
   * The grid the current settings describe (what RequestInformation announces): whole
   * extent, origin and spacing. Returns false, with an error, on bad settings.
   */
  bool ComputeGrid(int wholeExtent[6], double origin[3], double spacing[3]);

  ///@{
  /**
   * The vtkSMPTools backend and thread count the filters of this module run their loops
   * on. Debian's VTK defaults to "Sequential"; these filters then use "STDThread" for
   * their own loops, unless VTK_SMP_BACKEND_IN_USE names a backend (that choice is kept).
   */
  static const char* GetSMPBackend();
  static int GetSMPNumberOfThreads();
  ///@}

  /** Includes the SDF's modification time. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSDFSampler();
  ~vtkSDFSampler() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkSDFNode* SDF = nullptr;
  double ModelBounds[6] = { -1.0, 1.0, -1.0, 1.0, -1.0, 1.0 };
  bool UseSDFBounds = true;
  double BoundsPadding = 0.05;
  int SampleDimensions[3] = { 64, 64, 64 };
  double Spacing[3] = { 0.0, 0.0, 0.0 };
  bool ComputeGradients = false;
  bool NarrowBand = false;
  double BandWidth = 0.0;
  int BlockSize = 8;
  double MemoryLimit = 0.0;
  vtkIdType NumberOfBlocks = 0;
  vtkIdType NumberOfSkippedBlocks = 0;

private:
  vtkSDFSampler(const vtkSDFSampler&) = delete;
  void operator=(const vtkSDFSampler&) = delete;
};

#endif
