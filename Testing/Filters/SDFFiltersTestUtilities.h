// SDFFiltersTestUtilities.h -- helpers of the Filters unit tests: an error catcher that
// keeps expected errors off the output window, and the scenes the tests sample.
#ifndef SDFFiltersTestUtilities_h
#define SDFFiltersTestUtilities_h

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPolyData.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFScene.h"
#include "vtkSDFSphere.h"
#include "vtkSDFTorus.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace sdftest
{
/** Records the error (and warning) events of the objects it watches. */
class ErrorCatcher
{
public:
  void Watch(vtkObject* o)
  {
    vtkNew<vtkCallbackCommand> cb;
    cb->SetClientData(this);
    cb->SetCallback(&ErrorCatcher::Callback);
    o->AddObserver(vtkCommand::ErrorEvent, cb);
    o->AddObserver(vtkCommand::WarningEvent, cb);
  }
  bool Has(const std::string& text) const
  {
    for (const auto& m : this->Messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::string All() const
  {
    std::string s;
    for (const auto& m : this->Messages)
    {
      s += m + "\n";
    }
    return s;
  }
  void Clear() { this->Messages.clear(); }
  std::vector<std::string> Messages;

private:
  static void Callback(vtkObject*, unsigned long, void* self, void* data)
  {
    static_cast<ErrorCatcher*>(self)->Messages.push_back(
      data ? static_cast<const char*>(data) : "(no message)");
  }
};

/** The embedded default scene's SDF at time t (t = 0.4 twists the column: L > 1). */
inline vtkSmartPointer<vtkSDFNode> DefaultSDF(double t = 0.4)
{
  vtkSmartPointer<vtkSDFScene> scene;
  scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  scene->SetTime(t);
  vtkSmartPointer<vtkSDFNode> sdf = scene->GetSDF();
  sdf->Update();
  return sdf;
}

/** DefaultSDF(t) as pipeline data (vtkSDFFieldData::MakeProxy); empty on failure. */
inline vtkSmartPointer<vtkPolyData> DefaultSDFProxy(double t)
{
  auto proxy = vtkSmartPointer<vtkPolyData>::New();
  std::string error;
  vtkSDFFieldData::MakeProxy(DefaultSDF(t), t, nullptr, 0, 1, proxy, error);
  return proxy;
}

inline vtkSmartPointer<vtkSDFNode> Sphere(double x, double y, double z, double r)
{
  auto s = vtkSmartPointer<vtkSDFSphere>::New();
  s->SetCenter(x, y, z);
  s->SetRadius(r);
  s->Update();
  return s;
}

inline vtkSmartPointer<vtkSDFNode> Torus(double x, double y, double z, double R, double r)
{
  auto t = vtkSmartPointer<vtkSDFTorus>::New();
  t->SetCenter(x, y, z);
  t->SetMajorRadius(R);
  t->SetMinorRadius(r);
  t->Update();
  return t;
}
}

#endif
