/**
 * @class   vtkSDFSurfaceRepresentation
 * @brief   ParaView's "SDF Surface" representation: sphere-traces the SDF that the
 *          displayed data carries, with ParaView's camera, lights and depth buffer.
 *
 * A vtkGeometryRepresentationWithFaces (the class of ParaView's "Surface") whose
 * mappers are vtkSDFSurfaceMapper: the geometry
 * filter and delivery of the superclass run as for "Surface" (vtkPVGeometryFilter keeps
 * field data), and the mapper traces the "SDF" field of the delivered block (see
 * vtkSDFFieldData) instead of drawing its cells. Material, opacity, lights and the
 * actor's transform are the superclass's. Data without an SDF shows nothing.
 *
 * Level of detail and back-face styles are turned off (SetSuppressLOD ignores its argument):
 * decimating the proxy box would drop the field data, and the cost of tracing follows the pixels.
 *
 * The tracing settings (SDFColoring, SDFMaximumSteps, ...) are forwarded to the
 * mapper. ParaView XML: Plugin/ParaView/SDFTrace/SDFRepresentation.xml, which adds
 * this representation to GeometryRepresentation, UnstructuredGridRepresentation and
 * UniformGridRepresentation (images carrying an SDF, e.g. a .vdb import).
 * Tests: Testing/ParaView/
 */
#ifndef vtkSDFSurfaceRepresentation_h
#define vtkSDFSurfaceRepresentation_h

#include "SDFTraceParaViewModule.h" // export macro
#include "vtkGeometryRepresentationWithFaces.h"

class vtkSDFSurfaceMapper;

class SDFTRACEPARAVIEW_EXPORT vtkSDFSurfaceRepresentation
  : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkSDFSurfaceRepresentation* New();
  vtkTypeMacro(vtkSDFSurfaceRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Always suppressed (see the class description). */
  void SetSuppressLOD(bool) override { this->SuppressLOD = true; }

  /**
   * Always FOLLOW_FRONTFACE: another back-face style would draw the proxy box's cells
   * with the superclass's back-face mapper.
   */
  void SetBackfaceRepresentation(int) override {}

  ///@{
  /** Forwarded to vtkSDFMapper (see its documentation). */
  void SetSDFColoring(int mode);
  int GetSDFColoring();
  void SetSDFMaximumSteps(int steps);
  int GetSDFMaximumSteps();
  void SetSDFPixelTolerance(double tolerance);
  double GetSDFPixelTolerance();
  void SetSDFShadows(bool on);
  bool GetSDFShadows();
  /** vtkSDFMapper::InlineConstants: faster frames, a shader rebuild per edit. */
  void SetSDFInlineConstants(bool on);
  bool GetSDFInlineConstants();
  void SetSDFShadowSoftness(double k);
  void SetSDFAmbientOcclusion(bool on);
  bool GetSDFAmbientOcclusion();
  void SetSDFAmbientOcclusionScale(double scale);
  void SetSDFColorRange(double lo, double hi);
  ///@}

  /**
   * The id arrays a selection reports, set on this representation's mappers (the
   * superclass assumes its own composite mapper). Selections name the proxy box's cells
   * and points: they tell which SDF is selected, not where on its surface.
   */
  void SetArrayIdNames(const char* pointArray, const char* cellArray) override;

  /** The mapper drawing the full-resolution frame. */
  vtkSDFSurfaceMapper* GetSDFMapper();

protected:
  vtkSDFSurfaceRepresentation();
  ~vtkSDFSurfaceRepresentation() override;

private:
  vtkSDFSurfaceRepresentation(const vtkSDFSurfaceRepresentation&) = delete;
  void operator=(const vtkSDFSurfaceRepresentation&) = delete;
};

#endif
