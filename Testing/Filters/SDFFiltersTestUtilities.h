// SDFFiltersTestUtilities.h -- helpers of the Filters unit tests: the scenes they sample
// (their error catcher is Testing/Core/SDFTestOutput.h's).
#ifndef SDFFiltersTestUtilities_h
#define SDFFiltersTestUtilities_h

#include "SDFTestOutput.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataSet.h"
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

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sdftest
{
/**
 * Updates alg (marked modified first) and expects an error containing text among those
 * errors caught since the call, and an empty output.
 */
inline void ExpectUpdateError(vtkAlgorithm* alg, ErrorCatcher& errors, const char* text)
{
  errors.Clear();
  alg->Modified();
  alg->Update();
  EXPECT_TRUE(errors.Contains(text)) << "expected '" << text << "', got:\n" << errors.All();
  EXPECT_EQ(vtkDataSet::SafeDownCast(alg->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
}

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

/**
 * A grid filter (vtkSDFSampler, vtkSDFMesher) of the default SDF carried as data at time
 * 0.4 and updated at time 1.0 (FromInput), and one given the SDF at 1.0 directly (Direct),
 * both on an nx x ny x nz grid.
 */
template <class Filter>
struct InputAndDirect
{
  vtkSmartPointer<vtkPolyData> Proxy = DefaultSDFProxy(0.4);
  vtkNew<Filter> FromInput;
  vtkNew<Filter> Direct;
  bool Updated = false;

  InputAndDirect(int nx, int ny, int nz)
  {
    this->FromInput->SetInputData(this->Proxy);
    this->FromInput->SetSampleDimensions(nx, ny, nz);
    this->Direct->SetSDF(DefaultSDF(1.0));
    this->Direct->SetSampleDimensions(nx, ny, nz);
    this->Direct->Update();
    this->Updated = vtkSDFFieldData::HasSDF(this->Proxy) && this->FromInput->UpdateTimeStep(1.0);
  }
};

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
