#include "vtkSDFDefaultScene.h"

#include "vtkObjectFactory.h"
#include "vtkSDFScene.h"

// Generated from Examples/scenes/default.json (see Core/CMakeLists.txt).
#include "sdftraceDefaultScene.h"

vtkStandardNewMacro(vtkSDFDefaultScene);

//------------------------------------------------------------------------------
std::string vtkSDFDefaultScene::GetJSON()
{
  return sdftraceDefaultScene;
}

//------------------------------------------------------------------------------
vtkSDFScene* vtkSDFDefaultScene::CreateScene()
{
  vtkSDFScene* scene = vtkSDFScene::New();
  // The text is ours and tested; a failure here is a bug, reported by the scene itself.
  if (!scene->ReadFromString(vtkSDFDefaultScene::GetJSON()))
  {
    scene->Delete();
    return nullptr;
  }
  return scene;
}

//------------------------------------------------------------------------------
void vtkSDFDefaultScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "JSON: " << vtkSDFDefaultScene::GetJSON().size() << " characters\n";
}
