// sdftraceScene.h -- the scene every sdftrace sub-command starts from: the file given
// on the command line, or the embedded default when none is.
#ifndef sdftraceScene_h
#define sdftraceScene_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"
#include "vtkSmartPointer.h"

#include <iostream>
#include <string>

/**
 * The scene at path (the default when empty), or nullptr after printing why. Every
 * section is checked, as importing it would (vtkSDFSceneImporter::ReadScene), so each
 * command refuses the same faulty files.
 */
inline vtkSmartPointer<vtkSDFScene> LoadSceneOrDefault(const std::string& path)
{
  vtkNew<vtkSDFSceneImporter> importer;
  vtkNew<vtkCallbackCommand> quiet; // the error is printed once below
  importer->AddObserver(vtkCommand::ErrorEvent, quiet);
  if (path.empty())
  {
    importer->SetScene(vtk::TakeSmartPointer(vtkSDFDefaultScene::CreateScene()));
  }
  else
  {
    importer->SetFileName(path.c_str());
  }
  if (!importer->ReadScene())
  {
    // The importer's errors name the file already.
    std::cerr << "sdftrace: " << importer->GetLastError() << "\n";
    return nullptr;
  }
  return importer->GetScene();
}

/** LoadSceneOrDefault(path), set to `time` when the command was given one (--time). */
inline vtkSmartPointer<vtkSDFScene> LoadSceneOrDefault(
  const std::string& path, bool haveTime, double time)
{
  vtkSmartPointer<vtkSDFScene> scene = LoadSceneOrDefault(path);
  if (scene && haveTime)
  {
    scene->SetTime(time);
  }
  return scene;
}

/**
 * An importer of scene into win, read; nullptr after printing why. Its mapper and actor
 * are then the SDF's, and callers may change them before rendering.
 */
inline vtkSmartPointer<vtkSDFSceneImporter> ImportScene(vtkSDFScene* scene, vtkRenderWindow* win)
{
  auto importer = vtkSmartPointer<vtkSDFSceneImporter>::New();
  vtkNew<vtkCallbackCommand> quiet; // the error is printed once below
  importer->AddObserver(vtkCommand::ErrorEvent, quiet);
  importer->SetScene(scene);
  importer->SetRenderWindow(win);
  importer->Read();
  if (*importer->GetLastError())
  {
    std::cerr << "sdftrace: " << importer->GetLastError() << "\n";
    return nullptr;
  }
  importer->RemoveAllObservers();
  return importer;
}

#endif
