// VTK's geometric pickers on SDF actors. vtkCellPicker intersects the cells of a mapper's
// input and vtkPointPicker its points; vtkSDFMapper's input reaches it without either
// (vtkSDFFieldDataPass), so neither ever reports the invisible proxy box: through a
// torus's hole the mesh behind is picked, on the torus's surface the SDF actor is not
// picked at all (vtkSDFPicker picks it on its true surface), in front of a mesh the mesh
// behind is what is reported. The same holds when the scene arrives as pipeline data (a
// box polydata carrying the scene in its field data). vtkPicker picks SDF actors by their
// bounds, as it picks every prop.
#include "SDFRenderTestUtilities.h"

#include "vtkCellPicker.h"
#include "vtkFieldData.h"
#include "vtkPicker.h"
#include "vtkPointPicker.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFPicker.h"
#include "vtkSDFSceneIO.h"
#include "vtkSDFTorus.h"
#include "vtkStringArray.h"

namespace
{
using namespace sdftest;

using SDFMapperCellPicker = RenderTest;

/** A torus (in the XZ plane) seen from +Y, a mesh sphere below it, both in view. */
struct Scene : ViewScene
{
  static constexpr double Eye[3] = { 0.0, 6.0, 0.0 };
  static constexpr double Up[3] = { 0.0, 0.0, -1.0 };
  vtkSmartPointer<vtkSDFTorus> Torus = vtkSmartPointer<vtkSDFTorus>::New();
  vtkSmartPointer<vtkActor> TorusActor;
  vtkSmartPointer<vtkActor> Mesh = MeshSphereActor(0.0, -2.0, 0.0, 0.4, 128);

  /** The torus through SetSDF, or as pipeline data: a box polydata carrying its JSON. */
  explicit Scene(bool throughInput)
    : ViewScene(Eye, Up)
  {
    this->Torus->SetCenter(0.0, 0.0, 0.0);
    this->Torus->SetMajorRadius(0.75);
    this->Torus->SetMinorRadius(0.3);
    vtkSDFMapper* mapper = nullptr;
    this->TorusActor = SDFActor(this->Torus, &mapper);
    if (throughInput)
    {
      vtkNew<vtkPolyData> carrier;
      vtkNew<vtkSphereSource> box; // any geometry with cells over the torus
      box->SetRadius(1.2);
      box->Update();
      carrier->DeepCopy(box->GetOutput());
      vtkNew<vtkStringArray> sdf;
      sdf->SetName(vtkSDFFieldData::GetSDFArrayName());
      sdf->InsertNextValue(vtkSDFSceneIO::WriteNode(this->Torus));
      carrier->GetFieldData()->AddArray(sdf);
      mapper->SetSDF(nullptr);
      mapper->SetInputData(carrier);
    }
    this->Renderer->AddActor(this->TorusActor);
    this->Renderer->AddActor(this->Mesh);
    this->Render();
  }
};
}

//------------------------------------------------------------------------------
TEST_F(SDFMapperCellPicker, NeverReportsTheProxyBox)
{
  for (const bool throughInput : { false, true })
  {
    SCOPED_TRACE(throughInput ? "scene through the input" : "scene through SetSDF");
    Scene scene(throughInput);
    ASSERT_NE(scene.TorusActor->GetMapper()->GetBounds(), nullptr);
    // The SDF is drawn (the precondition of the picks below being about it).
    EXPECT_GT(GrabRGB(scene.Window).CountNonBackground(), 2000u);

    // Through the hole: the mesh sphere behind, on its top.
    vtkNew<vtkCellPicker> cellPicker;
    double d[2];
    scene.ToDisplay(0.0, 0.0, 0.0, d);
    ASSERT_EQ(cellPicker->Pick(d[0], d[1], 0.0, scene.Renderer), 1);
    EXPECT_EQ(cellPicker->GetActor(), scene.Mesh.Get());
    EXPECT_NEAR(cellPicker->GetPickPosition()[1], -1.6, 1e-3);

    // On the top of the torus's tube, in front of nothing: no pick at all.
    scene.ToDisplay(0.75, 0.3, 0.0, d);
    EXPECT_EQ(cellPicker->Pick(d[0], d[1], 0.0, scene.Renderer), 0);
    EXPECT_EQ(cellPicker->GetActor(), nullptr);
    // vtkSDFPicker picks it there, on the surface.
    vtkNew<vtkSDFPicker> sdfPicker;
    ASSERT_EQ(sdfPicker->Pick(d[0], d[1], 0.0, scene.Renderer), 1);
    EXPECT_EQ(sdfPicker->GetActor(), scene.TorusActor.Get());
    EXPECT_NEAR(sdfPicker->GetPickPosition()[1], 0.3, 1e-3);

    // Points: none on the SDF actor, whose input carries no geometry.
    vtkNew<vtkPointPicker> pointPicker;
    pointPicker->SetTolerance(0.05);
    scene.ToDisplay(1.05, 0.3, 1.05, d); // a corner of the torus's box
    EXPECT_EQ(pointPicker->Pick(d[0], d[1], 0.0, scene.Renderer), 0);
    EXPECT_EQ(scene.TorusActor->GetMapper()->GetInput()->GetNumberOfCells(), 0);
    EXPECT_EQ(scene.TorusActor->GetMapper()->GetInput()->GetNumberOfPoints(), 0);

    // vtkPicker picks props by their bounds: the SDF's, as for a mesh.
    vtkNew<vtkPicker> boundsPicker;
    scene.ToDisplay(0.75, 0.3, 0.0, d);
    ASSERT_EQ(boundsPicker->Pick(d[0], d[1], 0.0, scene.Renderer), 1);
    EXPECT_EQ(boundsPicker->GetActor(), scene.TorusActor.Get());
  }
}
