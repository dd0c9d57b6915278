/**
 * @class   vtkSDFProxyGeometry
 * @brief   The geometry vtkSDFMapper draws so that the fragment shader runs where the
 *          SDF may be: the SDF's box, or a quad covering the view for an unbounded SDF.
 *
 * Input: a box (model coordinates), or a renderer and an actor. Output: triangles in a
 * vtkPolyData. Example: vtkSDFMapper::PrepareScene and vtkSDFMapper::RenderPiece.
 */
#ifndef vtkSDFProxyGeometry_h
#define vtkSDFProxyGeometry_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkObject.h"

class vtkActor;
class vtkPolyData;
class vtkRenderer;

class SDFTRACERENDERING_EXPORT vtkSDFProxyGeometry : public vtkObject
{
public:
  static vtkSDFProxyGeometry* New();
  vtkTypeMacro(vtkSDFProxyGeometry, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The box b as twelve triangles, counter-clockwise seen from outside. */
  static void MakeBox(const double b[6], vtkPolyData* out);

  /**
   * A quad just before the far plane of ren's camera covering its viewport, in the
   * actor's model coordinates, and `box`, the axis-aligned box of the view frustum there.
   * The quad reaches every pixel; the tracer clips each ray to the near and far planes.
   */
  static void MakeViewQuad(vtkRenderer* ren, vtkActor* actor, vtkPolyData* out, double box[6]);

protected:
  vtkSDFProxyGeometry() = default;
  ~vtkSDFProxyGeometry() override = default;

private:
  vtkSDFProxyGeometry(const vtkSDFProxyGeometry&) = delete;
  void operator=(const vtkSDFProxyGeometry&) = delete;
};

#endif
