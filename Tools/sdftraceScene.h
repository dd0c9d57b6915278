// sdftraceScene.h -- the scene every sdftrace sub-command starts from: the file given
// on the command line, or the embedded default when none is.
#ifndef sdftraceScene_h
#define sdftraceScene_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFScene.h"
#include "vtkSmartPointer.h"

#include <iostream>
#include <string>

/** The scene at path (the default when empty), or nullptr after printing why. */
inline vtkSmartPointer<vtkSDFScene> LoadSceneOrDefault(const std::string& path)
{
  vtkSmartPointer<vtkSDFScene> scene;
  if (path.empty())
  {
    scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  }
  else
  {
    scene = vtkSmartPointer<vtkSDFScene>::New();
    vtkNew<vtkCallbackCommand> quiet; // the error is printed once below
    scene->AddObserver(vtkCommand::ErrorEvent, quiet);
    if (!scene->ReadFromFile(path.c_str()))
    {
      // vtkSDFScene::ReadFromFile's errors name the file already.
      std::cerr << "sdftrace: " << scene->GetLastError() << "\n";
      return nullptr;
    }
  }
  if (!scene || !scene->GetSDF())
  {
    std::cerr << "sdftrace: the scene has no SDF\n";
    return nullptr;
  }
  return scene;
}

#endif
