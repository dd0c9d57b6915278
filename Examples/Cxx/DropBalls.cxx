// DropBalls -- SDFTrace::Particles from an application: balls dropped on a plane with a
// sphere on it, simulated by vtkSDFParticleFilter's CPU reference (no display needed).
// Usage: DropBalls [balls]
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFParticleFilter.h"
#include "vtkSDFPlane.h"
#include "vtkSDFSphere.h"

#include <algorithm>
#include <cstdlib>
#include <iostream>

int main(int argc, char* argv[])
{
  const vtkIdType balls = argc > 1 ? std::atoi(argv[1]) : 500;
  if (balls < 1)
  {
    std::cerr << "DropBalls: the number of balls must be positive\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkSDFPlane> floor; // y = 0, normal +y
  vtkNew<vtkSDFSphere> rock;
  rock->SetCenter(0, 0, 0);
  rock->SetRadius(0.5);
  vtkNew<vtkSDFBoolean> ground;
  ground->AddChild(floor);
  ground->AddChild(rock);

  vtkNew<vtkSDFParticleFilter> drop;
  drop->SetSDF(ground);
  drop->UseGPUOff();
  drop->SetNumberOfParticles(balls);
  drop->SetEmitterBounds(-1, 1, 1, 2, -1, 1);
  drop->SetRadiusRange(0.04, 0.06);
  drop->SetTimeStep(0.02);
  drop->SetNumberOfTimeSteps(100);
  drop->UpdateTimeStep(2.0);
  vtkPolyData* out = drop->GetOutput();

  double lowest = 1e30;
  double highest = -1e30;
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
  {
    const double y = out->GetPoint(i)[1];
    lowest = std::min(lowest, y);
    highest = std::max(highest, y);
  }
  // After 2 s every ball has fallen out of the emitter onto the ground and none is below it.
  if (out->GetNumberOfPoints() != balls || lowest < 0.03 || highest > 1.0)
  {
    std::cerr << "DropBalls: " << out->GetNumberOfPoints() << " balls, heights in [" << lowest
              << ", " << highest << "]\n";
    return EXIT_FAILURE;
  }
  std::cout << "DropBalls: " << balls << " balls at rest, heights in [" << lowest << ", " << highest
            << "]\n";
  return EXIT_SUCCESS;
}
