/**
 * @class   vtkSDFMesher
 * @brief   Triangulates an iso-surface of an SDF node tree: SDF -> vtkPolyData.
 *
 * Input: the SDF, set with SetSDF(), or else, on the optional input port 0, any data
 * object carrying one in its field data (vtkSDFFieldData: e.g. vtkSDFSceneSource's
 * output; evaluated at the request's UPDATE_TIME_STEP, else at its "SDFTime"; its
 * "SDFBounds" bound an unbounded SDF). SetSDF() wins when both are given. The input is
 * requested whole; a mesh of the input's SDF carries that SDF's field arrays on and its
 * time as DATA_TIME_STEP, so vtkSDFMeshAccuracy downstream finds the SDF (ParaView's
 * "SDF Mesh", Plugin/ParaView/SDFTrace/SDFFilters.xml). Output: the triangles of the IsoValue
 * (default 0) surface of the SDF sampled on the grid of ModelBounds and
 * SampleDimensions or Spacing (the same grid as vtkSDFSampler's, same properties),
 * contoured by vtkFlyingEdges3D; point data "Normals" (unit SDF gradients) with
 * ComputeNormals. Triangles face outwards: their winding follows the SDF's gradient.
 *
 * Two paths give the same surface:
 * - dense (Sparse off): vtkSDFSampler over the whole grid, then vtkFlyingEdges3D;
 * - sparse (Sparse on, the default): the cells are cut into bricks of BrickSize^3, cut
 *   into blocks of BlockSize^3. A box whose centre value c satisfies
 *   |c - IsoValue| > L * r (L: the SDF's Lipschitz constant, r: the box's half-diagonal)
 *   cannot hold the surface: such bricks are skipped whole, such blocks are not
 *   evaluated but filled with a value of the sign they were proven to have. Each brick
 *   with a kept block is contoured by vtkFlyingEdges3D as a small image (one layer of
 *   points shared with its neighbours), the bricks in parallel; their triangles are
 *   concatenated and the points they share merged. Every point of a kept block is
 *   evaluated at the same float position as in the dense grid, and a cell of a skipped
 *   block has corners of one sign only, so every cell makes the same triangles: the
 *   meshes have the same triangle count and point positions. The cost follows the
 *   surface's area.
 *
 * With MergePoints (default on) both paths merge coincident points with
 * vtkStaticCleanPolyData (tolerance 0), which the sparse path needs at block seams.
 * The output honours piece requests (UPDATE_PIECE_NUMBER, UPDATE_NUMBER_OF_PIECES):
 * piece p of n meshes the p-th n-th of the block layers along z, so pieces hold disjoint
 * triangles. Bad settings (no SDF, NaN or non-positive sizes, empty bounds, a dense grid
 * too large for memory) are errors, never a crash.
 *
 * Example:
 * @code
 * vtkNew<vtkSDFMesher> mesher;
 * mesher->SetSDF(scene->GetSDF());
 * mesher->SetSampleDimensions(256, 256, 256);
 * vtkNew<vtkXMLPolyDataWriter> writer;
 * writer->SetInputConnection(mesher->GetOutputPort());
 * @endcode
 * (Tools/sdftraceSampleCommands.cxx, `sdftrace mesh`.)
 */
#ifndef vtkSDFMesher_h
#define vtkSDFMesher_h

#include "SDFTraceFiltersModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSDFGridMacros.h" // vtkSDFGridPropertiesMacro

class SDFTRACEFILTERS_EXPORT vtkSDFMesher : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFMesher* New();
  vtkTypeMacro(vtkSDFMesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The level of the surface (default 0, the SDF's own surface). */
  vtkSetMacro(IsoValue, double);
  vtkGetMacro(IsoValue, double);
  ///@}

  ///@{
  /** Sparse (narrow-band blocks only, the default) or dense path. */
  vtkSetMacro(Sparse, bool);
  vtkGetMacro(Sparse, bool);
  vtkBooleanMacro(Sparse, bool);
  ///@}

  ///@{
  /**
   * The sparse path tests blocks of BlockSize^3 cells (default 4) for the surface and
   * contours bricks of BrickSize^3 cells (default 32, rounded up to a multiple of
   * BlockSize): small blocks evaluate few points, large bricks make few calls of
   * vtkFlyingEdges3D, whose per-call cost is that of thousands of evaluations.
   */
  vtkSetClampMacro(BlockSize, int, 2, 256);
  vtkGetMacro(BlockSize, int);
  vtkSetClampMacro(BrickSize, int, 2, 1024);
  vtkGetMacro(BrickSize, int);
  ///@}

  ///@{
  /** Point normals from the SDF's gradient at each vertex (default on). */
  vtkSetMacro(ComputeNormals, bool);
  vtkGetMacro(ComputeNormals, bool);
  vtkBooleanMacro(ComputeNormals, bool);
  ///@}

  ///@{
  /** Merge coincident points (default on; the sparse path's seams need it). */
  vtkSetMacro(MergePoints, bool);
  vtkGetMacro(MergePoints, bool);
  vtkBooleanMacro(MergePoints, bool);
  ///@}

  ///@{
  /**
   * Statistics of the last execution: blocks of the piece, blocks kept (that may hold
   * the surface; all of them on the dense path), SDF evaluations (grid points, plus the
   * brick and block tests) and bytes of the largest grid buffers held at once (the
   * sampled image on the dense path; one brick's values and flags per thread on the
   * sparse path).
   */
  vtkGetMacro(NumberOfBlocks, vtkIdType);
  vtkGetMacro(NumberOfBandBlocks, vtkIdType);
  vtkGetMacro(NumberOfEvaluations, vtkIdType);
  vtkGetMacro(GridBytes, vtkIdType);
  ///@}

  /**
   * The SDF to mesh (SetSDF(), else the one input port 0 carries), the grid and its
   * MemoryLimit, as in vtkSDFSampler (vtkSDFGridMacros.h). Ends in the protected section.
   */
  vtkSDFGridPropertiesMacro();

  vtkSDFMesher();
  ~vtkSDFMesher() override;

  double IsoValue = 0.0;
  bool Sparse = true;
  int BlockSize = 4, BrickSize = 32; // cells along a block side and along a brick side
  bool ComputeNormals = true;
  bool MergePoints = true;
  vtkIdType NumberOfBlocks = 0;
  vtkIdType NumberOfBandBlocks = 0;
  vtkIdType NumberOfEvaluations = 0;
  vtkIdType GridBytes = 0;

private:
  vtkSDFMesher(const vtkSDFMesher&) = delete;
  void operator=(const vtkSDFMesher&) = delete;
};

#endif
