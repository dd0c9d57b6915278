#include "vtkSDFProxyGeometry.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"

#include <algorithm>

vtkStandardNewMacro(vtkSDFProxyGeometry);

namespace
{
template <size_t N>
void SetTriangles(vtkPolyData* out, vtkPoints* points, const vtkIdType (&tris)[N][3])
{
  vtkNew<vtkCellArray> polys;
  for (const auto& t : tris)
  {
    polys->InsertNextCell(3, t);
  }
  out->Initialize();
  out->SetPoints(points);
  out->SetPolys(polys);
}
}

//------------------------------------------------------------------------------
void vtkSDFProxyGeometry::MakeBox(const double b[6], vtkPolyData* out)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 8; ++i)
  {
    points->InsertNextPoint(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]);
  }
  const vtkIdType tris[12][3] = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
  SetTriangles(out, points, tris);
}

//------------------------------------------------------------------------------
void vtkSDFProxyGeometry::MakeViewQuad(
  vtkRenderer* ren, vtkActor* actor, vtkPolyData* out, double box[6])
{
  // Normalized device coordinates back to model coordinates: the frustum in the SDF's frame.
  vtkCamera* cam = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> dcmc;
  vtkMatrix4x4::Invert(
    cam->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1.0, 1.0), dcmc);
  if (!actor->GetIsIdentity())
  {
    vtkNew<vtkMatrix4x4> wcmc;
    vtkMatrix4x4::Invert(actor->GetMatrix(), wcmc);
    vtkMatrix4x4::Multiply4x4(wcmc, dcmc, dcmc);
  }
  auto toModel = [&](double x, double y, double z, double p[3])
  {
    double h[4] = { x, y, z, 1.0 };
    dcmc->MultiplyPoint(h, h);
    for (int i = 0; i < 3; ++i)
    {
      p[i] = h[i] / h[3];
    }
  };
  vtkMath::UninitializeBounds(box);
  vtkNew<vtkPoints> quad;
  for (int i = 0; i < 8; ++i)
  {
    const double x = (i & 1) ? 1.0 : -1.0;
    const double y = (i & 2) ? 1.0 : -1.0;
    double p[3];
    toModel(x, y, (i & 4) ? 1.0 : -1.0, p);
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = i ? std::min(box[2 * a], p[a]) : p[a];
      box[2 * a + 1] = i ? std::max(box[2 * a + 1], p[a]) : p[a];
    }
    if (i < 4)
    {
      toModel(x, y, 0.9999, p);
      quad->InsertNextPoint(p);
    }
  }
  const vtkIdType tris[2][3] = { { 0, 1, 3 }, { 0, 3, 2 } };
  SetTriangles(out, quad, tris);
}

//------------------------------------------------------------------------------
void vtkSDFProxyGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
