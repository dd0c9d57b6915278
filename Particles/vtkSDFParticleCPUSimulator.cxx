#include "vtkSDFParticleCPUSimulator.h"

#include "vtkObjectFactory.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleShared.h"
#include "vtkSMPTools.h"

#include <cmath>
#include <cstdlib>
#include <string>

vtkStandardNewMacro(vtkSDFParticleCPUSimulator);

namespace
{
// Runs f on the STDThread backend when nobody chose one: Debian's VTK is built with it
// but defaults to Sequential, and this loop exists to use every core.
template <typename F>
void RunOnThreads(F&& f)
{
  const char* env = std::getenv("VTK_SMP_BACKEND_IN_USE");
  const char* current = vtkSMPTools::GetBackend();
  if ((!env || !*env) && current && std::string(current) == "Sequential")
  {
    vtkSMPTools::LocalScope(vtkSMPTools::Config{ 0, "STDThread", false }, f);
  }
  else
  {
    f();
  }
}
}

//------------------------------------------------------------------------------
vtkSDFParticleCPUSimulator::vtkSDFParticleCPUSimulator() = default;
vtkSDFParticleCPUSimulator::~vtkSDFParticleCPUSimulator() = default;

//------------------------------------------------------------------------------
const char* vtkSDFParticleCPUSimulator::GetEffectiveBackend()
{
  static std::string backend;
  RunOnThreads([&]() { backend = vtkSMPTools::GetBackend(); });
  return backend.c_str();
}

//------------------------------------------------------------------------------
bool vtkSDFParticleCPUSimulator::SetState(const sdftrace::particles::State& state)
{
  this->Balls = state;
  this->NumberOfBalls = state.GetNumberOfBalls();
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleCPUSimulator::GetState(sdftrace::particles::State& state)
{
  state = this->Balls;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleCPUSimulator::Step(vtkSDFNode* sdf, const sdftrace::particles::Settings& s)
{
  using namespace sdftrace::particles;
  if (!sdf)
  {
    return this->Fail("Step needs an SDF");
  }
  const double lipschitz = sdf->GetLipschitz();
  if (!(lipschitz > 0.0) || !std::isfinite(lipschitz))
  {
    return this->Fail("Invalid Lipschitz constant ", lipschitz);
  }
  SDFParticleParameters k;
  k.Gravity = glm::vec3(s.Gravity[0], s.Gravity[1], s.Gravity[2]);
  k.TimeStep = s.SubStepLength;
  k.Restitution = s.Restitution;
  k.Friction = s.Friction;
  k.Damping = s.Damping;
  k.InvLipschitz = static_cast<float>(1.0 / lipschitz);
  k.PushOutIterations = s.PushOutIterations;
  k.SubSteps = s.SubSteps;
  k.SDFChanged = s.SDFChanged ? 1 : 0;

  float* pr = this->Balls.PositionRadius.data();
  float* vs = this->Balls.VelocitySpare.data();
  const vtkSDFNode* node = sdf;
  RunOnThreads(
    [&]()
    {
      vtkSMPTools::For(0, this->NumberOfBalls,
        [&](vtkIdType begin, vtkIdType end)
        {
          SetCurrentNode(node);
          for (vtkIdType i = begin; i < end; ++i)
          {
            float* x = pr + 4 * i;
            float* u = vs + 4 * i;
            SDFParticle b;
            b.Position = glm::vec3(x[0], x[1], x[2]);
            b.Radius = x[3];
            b.Velocity = glm::vec3(u[0], u[1], u[2]);
            b.Spare = u[3];
            b = sdfParticleStep(b, k);
            x[0] = b.Position.x;
            x[1] = b.Position.y;
            x[2] = b.Position.z;
            x[3] = b.Radius;
            u[0] = b.Velocity.x;
            u[1] = b.Velocity.y;
            u[2] = b.Velocity.z;
            u[3] = b.Spare;
          }
        });
    });
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleCPUSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << GetEffectiveBackend() << "\n";
}
