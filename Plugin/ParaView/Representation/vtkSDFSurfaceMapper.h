/**
 * @class   vtkSDFSurfaceMapper
 * @brief   vtkSDFMapper for ParaView's delivered data: picks the SDF block of a
 *          composite input and traces it within that block's box.
 *
 * ParaView's geometry representations hand their mappers a vtkMultiBlockDataSet (the
 * output of vtkPVGeometryFilter, which keeps field data). SetInputDataObject() copies
 * the first block whose field data holds an "SDF" (vtkSDFFieldData) into the mapper's
 * one, fixed input, so that new data (an animation frame) updates the SDF's values
 * without rebuilding the shader; only a change of the tree's structure rebuilds it.
 *
 * When the block is a box made by this project's sources and filters (it carries
 * "SDFBounds"), the block's own bounds become ProxyBounds: under MPI each rank's piece
 * is a slab of the whole box, and each rank traces its slab only; IceT's depth
 * compositing joins the slabs into the whole surface. Input without an SDF, or an
 * empty piece, renders nothing and reports no error (a rank may hold no piece).
 *
 * Input: any data object. Output: rendering only.
 * Used by vtkSDFSurfaceRepresentation; tests in Testing/ParaView/.
 */
#ifndef vtkSDFSurfaceMapper_h
#define vtkSDFSurfaceMapper_h

#include "SDFTraceParaViewModule.h" // export macro
#include "vtkSDFMapper.h"
#include "vtkTimeStamp.h" // vtkTimeStamp

class vtkPolyData;

class SDFTRACEPARAVIEW_EXPORT vtkSDFSurfaceMapper : public vtkSDFMapper
{
public:
  static vtkSDFSurfaceMapper* New();
  vtkTypeMacro(vtkSDFSurfaceMapper, vtkSDFMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using vtkAlgorithm::SetInputDataObject;
  /** Keeps the SDF block of data (or a placeholder when there is none). */
  void SetInputDataObject(int port, vtkDataObject* data) override;

  /** Whether the current input carries an SDF to draw. */
  vtkGetMacro(HasSDFInput, bool);

  void RenderPiece(vtkRenderer* ren, vtkActor* act) override;
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

protected:
  vtkSDFSurfaceMapper();
  ~vtkSDFSurfaceMapper() override;

  bool HasSDFInput = false;
  vtkPolyData* Carrier = nullptr;
  vtkDataObject* Block = nullptr; // compared only, never dereferenced
  vtkTimeStamp CopyTime;

private:
  vtkSDFSurfaceMapper(const vtkSDFSurfaceMapper&) = delete;
  void operator=(const vtkSDFSurfaceMapper&) = delete;
};

#endif
