/**
 * @class   vtkSDFPicker
 * @brief   Picks SDF actors on their true surface and every other prop as vtkCellPicker
 *          does; the nearest hit along the ray wins.
 *
 * vtkSDFMapper draws an invisible proxy box, which is all that vtkCellPicker sees of an
 * SDF actor (vtkHardwareSelector and vtkPropPicker select it by its traced pixels, but
 * give no surface point). This picker sphere-traces the pick ray on the
 * CPU through the mapper's node tree instead: for every visible, pickable vtkActor whose
 * mapper is a vtkSDFMapper it maps the ray into the actor's model coordinates (the
 * inverse of the actor's matrix), clips it to the camera's near/far range and to the box
 * the mapper traces in (the SDF's bounds, limited by ProxyBounds; an unbounded SDF such
 * as a plane is traced over the whole range), sphere-traces with a tolerance of
 * RelativeTolerance times the box's diagonal (the bounded part's for an unbounded SDF)
 * until the value changes sign, and bisects to the zero crossing. All other props (meshes,
 * volumes, images) go through vtkCellPicker's own code, which keeps a hit only when it
 * is nearer than the best so far: a mesh in front of an SDF wins, and the other way
 * round. A ray that starts inside the solid (the near plane cuts it) hits where it
 * starts, as in the mapper.
 *
 * It is a vtkCellPicker so that it stands in wherever one is used (interactors, widgets)
 * and keeps its API: GetPickPosition() (world), GetPickNormal() (world, unit length:
 * for an SDF the gradient by central differences, through the actor's normal matrix),
 * GetMapperPosition() / GetMapperNormal() (model coordinates), GetActor(),
 * GetViewProp(), GetMapper(), GetProp3Ds() / GetPickedPositions() (every prop hit, at
 * its nearest hit), GetCellId() and the other cell results for mesh hits (-1 for an SDF
 * hit, whose GetDataSet() is nullptr). It adds GetSDFNode() (the picked actor's tree),
 * GetLeafNode() (the primitive whose surface was hit), GetLeafPosition() and
 * GetDistance(). Pick() returns 1 on a hit and 0 on a miss and fires StartPickEvent,
 * PickEvent (on a hit) and EndPickEvent as vtkPicker does.
 *
 * Input: Pick(x, y, 0, renderer) with display coordinates, or Pick3DRay() / Pick3DPoint()
 * in world coordinates; PickFromList() limits the candidates as for any vtkPicker.
 * Output: the results above. Example: Testing/Rendering/TestSDFPicker.cxx
 */
#ifndef vtkSDFPicker_h
#define vtkSDFPicker_h

#include "SDFTraceRenderingModule.h" // export macro
#include "vtkCellPicker.h"

class vtkSDFMapper;
class vtkSDFNode;

class SDFTRACERENDERING_EXPORT vtkSDFPicker : public vtkCellPicker
{
public:
  static vtkSDFPicker* New();
  vtkTypeMacro(vtkSDFPicker, vtkCellPicker);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Step cap of the CPU sphere tracing per actor (default 10000, the GPU's is 256). */
  vtkSetClampMacro(MaximumSteps, int, 1, 10000000);
  vtkGetMacro(MaximumSteps, int);
  ///@}

  ///@{
  /**
   * Trace tolerance as a fraction of the traced box's diagonal (default 1e-6): closer
   * than it to the surface the trace steps at least that far, to bracket the crossing
   * that bisection then refines. Features thinner than it may be stepped over.
   */
  vtkSetClampMacro(RelativeTolerance, double, 1e-9, 1e-2);
  vtkGetMacro(RelativeTolerance, double);
  ///@}

  /** The node tree of the picked SDF actor (the mapper's GetEffectiveSDF()), or nullptr. */
  vtkGetObjectMacro(SDFNode, vtkSDFNode);

  /**
   * The leaf of GetSDFNode() whose surface was hit: the tree is descended from the root,
   * each child evaluated at the hit mapped into its own frame; a fold (union,
   * intersection, difference, their smooth versions, blend) follows the child whose
   * value is closest to its own. nullptr unless an SDF was hit.
   */
  vtkGetObjectMacro(LeafNode, vtkSDFNode);

  /** The hit in the frame of GetLeafNode() (after every transform above it). */
  vtkGetVector3Macro(LeafPosition, double);

  /**
   * World distance along the pick ray from its start (the near clipping plane for
   * Pick(), the given point for Pick3DRay()) to the hit; -1 on a miss.
   */
  double GetDistance();

protected:
  vtkSDFPicker();
  ~vtkSDFPicker() override;

  /** Traces the SDF actors first, then lets vtkPicker's loop pick the other props. */
  int Pick3DInternal(vtkRenderer* ren, double p1World[4], double p2World[4]) override;

  /** vtkCellPicker's, except for SDF actors (traced by Pick3DInternal instead). */
  double IntersectWithLine(const double p1[3], const double p2[3], double tol,
    vtkAssemblyPath* path, vtkProp3D* prop, vtkAbstractMapper3D* mapper) override;

  /** Also forgets the SDF results (called whenever a nearer hit replaces the last). */
  void ResetPickInfo() override;

  /**
   * Sphere-traces the segment p1 -> p2 (model coordinates) through the mapper's SDF.
   * Returns the hit's parameter t in [0, 1] along the segment and fills the position and
   * the unit normal (model coordinates), or VTK_DOUBLE_MAX on a miss.
   */
  virtual double IntersectSDFWithLine(
    const double p1[3], const double p2[3], vtkSDFMapper* mapper, double x[3], double n[3]);

  /**
   * The leaf of `root` whose surface passes through x (model coordinates), and x in its
   * frame.
   */
  vtkSDFNode* FindLeaf(vtkSDFNode* root, const double x[3], double leafX[3]);

  int MaximumSteps = 10000;
  double RelativeTolerance = 1e-6;
  vtkSDFNode* SDFNode = nullptr;
  vtkSDFNode* LeafNode = nullptr;
  double LeafPosition[3] = { 0.0, 0.0, 0.0 };
  // Length of the last pick segment (world), which GlobalTMin is a fraction of.
  double SegmentLength = 0.0;

private:
  vtkSDFPicker(const vtkSDFPicker&) = delete;
  void operator=(const vtkSDFPicker&) = delete;
};

#endif
