// DefaultScene -- the embedded default scene sphere-traced beside an extra
// VTK mesh, written to a PNG. Usage: DefaultScene [out.png] [time]
#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  const char* out = argc > 1 ? argv[1] : "DefaultScene.png";
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());

  // The scene's SDF actor, props, lights, camera and background, into the window's
  // renderer (created by the importer, as any vtkImporter does).
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  vtkNew<vtkSDFSceneImporter> importer;
  importer->SetScene(scene);
  importer->SetRenderWindow(window);
  importer->Read();
  if (*importer->GetLastError())
  {
    return EXIT_FAILURE;
  }
  if (argc > 2)
  {
    importer->UpdateTimeStep(std::atof(argv[2]));
  }
  vtkRenderer* renderer = importer->GetRenderer();

  // One more ordinary mesh, pushed into the column: the depth test sorts it out.
  vtkNew<vtkSphereSource> ball;
  ball->SetCenter(0, -10, 3);
  ball->SetRadius(2);
  ball->SetThetaResolution(48);
  ball->SetPhiResolution(48);
  vtkNew<vtkPolyDataMapper> ballMapper;
  ballMapper->SetInputConnection(ball->GetOutputPort());
  vtkNew<vtkActor> ballActor;
  ballActor->SetMapper(ballMapper);
  ballActor->GetProperty()->SetColor(0.95, 0.9, 0.3);
  renderer->AddActor(ballActor);

  window->SetSize(400, 300);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(out);
  writer->Write();
  std::cout << "DefaultScene: wrote " << out << "\n";
  return EXIT_SUCCESS;
}
