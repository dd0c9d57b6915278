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
#include "vtkSDFGridMacros.h" // vtkSDFGridPropertiesMacro

class SDFTRACEFILTERS_EXPORT vtkSDFSampler : public vtkImageAlgorithm
{
public:
  static vtkSDFSampler* New();
  vtkTypeMacro(vtkSDFSampler, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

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

  /**
   * The SDF to sample (SetSDF(), else the one input port 0 carries) and the grid:
   * ModelBounds or UseSDFBounds with BoundsPadding, SampleDimensions or Spacing,
   * and the largest output allocated, MemoryLimit (vtkSDFGridMacros.h). Ends in the
   * protected section.
   */
  vtkSDFGridPropertiesMacro();

  vtkSDFSampler();
  ~vtkSDFSampler() override;

  bool ComputeGradients = false;
  bool NarrowBand = false;
  double BandWidth = 0.0;
  int BlockSize = 8;
  vtkIdType NumberOfBlocks = 0, NumberOfSkippedBlocks = 0; // of the last update

private:
  vtkSDFSampler(const vtkSDFSampler&) = delete;
  void operator=(const vtkSDFSampler&) = delete;
};

#endif
