/**
 * @class   vtkSDFFieldData
 * @brief   Reads and writes an SDF node tree carried in a data object's field data.
 *
 * In a pipeline an SDF travels as data (see also Filters/README.md): a small
 * vtkPolyData, the box around the SDF, whose field data holds
 * - "SDF": a vtkStringArray with one value, the node tree as JSON (vtkSDFSceneIO),
 * - "SDFTime": a vtkDoubleArray with one value, the time of the expressions,
 * - "SDFBounds": a vtkDoubleArray with six values, the whole box (before a piece split),
 *   so that filters downstream of a piece still know the region of an unbounded SDF,
 * - for each grid node of the tree (`{"type": "grid", "field": "SDFGrid0"}`), its values
 *   and geometry ("SDFGrid0", "SDFGrid0Geometry"; vtkSDFGrid::WriteFieldArrays()), which
 *   MakeProxy() writes (renaming grids that share a name) and ReadNode() resolves.
 * This class is the one reader and writer of these arrays: the SDF sources and filters
 * (SDFTrace::Filters) write them with MakeProxy() and read their inputs with ReadNode();
 * vtkSDFOpenVDBReader's image carries its grid with WriteSDF(); vtkSDFMapper,
 * vtkSDFParticleFilter, the sampler, mesher, mesh accuracy and OpenVDB writer read them
 * through it, and PassSDF() hands them on to an output.
 *
 * A composite data set carries the SDF of its first leaf that has one or, failing that,
 * of its own field data (ParaView wraps data in multiblocks before rendering).
 *
 * Pieces: MakeProxy() cuts the box along its longest side into numberOfPieces slabs
 * and outputs slab `piece`; every slab carries the whole tree, so a renderer that
 * traces only its slab (ParaView's "SDF Surface" under MPI) composites into the whole.
 */
#ifndef vtkSDFFieldData_h
#define vtkSDFFieldData_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkObject.h"
#include "vtkSDFClassMacros.h" // vtkSDFObjectClassMacro

#include <string> // std::string

class vtkDataObject;
class vtkFieldData;
class vtkPolyData;
class vtkSDFNode;

class SDFTRACECORE_EXPORT vtkSDFFieldData : public vtkObject
{
  vtkSDFObjectClassMacro(vtkSDFFieldData);

public:
  ///@{
  /** Names of the field arrays. */
  static const char* GetSDFArrayName() { return "SDF"; }
  static const char* GetTimeArrayName() { return "SDFTime"; }
  static const char* GetBoundsArrayName() { return "SDFBounds"; }
  ///@}

  /**
   * The data object whose field data holds the "SDF" array: data itself, or for a
   * composite its first leaf with one, else the composite itself; nullptr if none.
   */
  static vtkDataObject* FindSDFData(vtkDataObject* data);

  /** Whether data (or one of its leaves) carries an SDF. */
  static bool HasSDF(vtkDataObject* data) { return FindSDFData(data) != nullptr; }

  /** The JSON text of the SDF data carries, or an empty string. */
  static std::string GetSDFText(vtkDataObject* data);

  /**
   * The time stored with the SDF ("SDFTime"); false when there is none. Falls back to
   * the data's DATA_TIME_STEP.
   */
  static bool GetTime(vtkDataObject* data, double& time);

  /** The whole region stored with the SDF ("SDFBounds"); false when there is none. */
  static bool GetRegion(vtkDataObject* data, double bounds[6]);

  /**
   * Adds the field data of input's SDF carrier (FindSDFData(): the SDF arrays and the
   * arrays of its grid nodes) to output's field data, so output carries the same SDF.
   * Nothing happens when input carries no SDF.
   */
  static void PassSDF(vtkDataObject* input, vtkDataObject* output);

#ifndef __VTK_WRAP__
  /**
   * A new node tree read from the SDF data carries, with its expressions evaluated at
   * `time`. Returns nullptr and fills `error` when there is no SDF or it is not valid.
   */
  VTK_NEWINSTANCE static vtkSDFNode* ReadNode(vtkDataObject* data, double time, std::string& error);

  /**
   * Replaces output with the box of node at `time` (8 points, 12 triangles facing
   * outwards) and the field arrays above. The box is the node's ComputeBounds(); an
   * unbounded node uses `region` (required then: pass nullptr or an empty box to make
   * unbounded trees an error). With numberOfPieces > 1 the output is one slab.
   * Returns false and fills `error` on failure (output then empty).
   */
  static bool MakeProxy(vtkSDFNode* node, double time, const double region[6], int piece,
    int numberOfPieces, vtkPolyData* output, std::string& error);

  /**
   * Adds node's JSON ("SDF") and the arrays of its grid nodes to fd, without time or
   * region (an image that carries itself as its SDF). False with error when a grid node
   * has no valid image.
   */
  static bool WriteSDF(vtkSDFNode* node, vtkFieldData* fd, std::string& error);
#endif

  /** Fills output with the 12 triangles of an axis-aligned box. */
  static void MakeBox(const double bounds[6], vtkPolyData* output);
};

#endif
