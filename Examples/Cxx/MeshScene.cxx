// MeshScene -- SDFTrace::Filters from an application: a box with a spherical bite is
// sampled to an image of distances (vtkSDFSampler) and meshed by flying edges
// (vtkSDFMesher). Usage: MeshScene [resolution]
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFBox.h"
#include "vtkSDFMesher.h"
#include "vtkSDFSampler.h"
#include "vtkSDFSphere.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  const int n = argc > 1 ? std::atoi(argv[1]) : 48;
  if (n < 8)
  {
    std::cerr << "MeshScene: the resolution must be at least 8\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkSDFBox> box;
  box->SetSize(1, 1, 1);
  vtkNew<vtkSDFSphere> bite;
  bite->SetCenter(1, 1, 1);
  bite->SetRadius(1);
  vtkNew<vtkSDFBoolean> shape;
  shape->SetOperationToDifference();
  shape->AddChild(box);
  shape->AddChild(bite);

  vtkNew<vtkSDFSampler> sampler;
  sampler->SetSDF(shape);
  sampler->SetModelBounds(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
  sampler->SetSampleDimensions(n, n, n);
  sampler->Update();
  double range[2];
  sampler->GetOutput()->GetPointData()->GetScalars()->GetRange(range);

  vtkNew<vtkSDFMesher> mesher;
  mesher->SetSDF(shape);
  mesher->SetModelBounds(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5);
  mesher->SetSampleDimensions(n, n, n);
  mesher->Update();
  const vtkIdType triangles = mesher->GetOutput()->GetNumberOfPolys();

  // The image holds both signs (the surface is inside the bounds), the mesh triangles.
  if (!(range[0] < 0 && range[1] > 0) || triangles == 0)
  {
    std::cerr << "MeshScene: distances in [" << range[0] << ", " << range[1] << "], " << triangles
              << " triangles\n";
    return EXIT_FAILURE;
  }
  std::cout << "MeshScene: " << n << "^3 distances in [" << range[0] << ", " << range[1] << "], "
            << triangles << " triangles\n";
  return EXIT_SUCCESS;
}
