#include "vtkSDFParticleCPUSimulator.h"

#include "vtkObjectFactory.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleShared.h"
#include "vtkSMPTools.h"

#include <algorithm>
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

// One ball of the state arrays (position and radius, velocity and clearance bound).
sdftrace::particles::SDFParticle LoadBall(const float* x, const float* u)
{
  sdftrace::particles::SDFParticle b;
  b.Position = glm::vec3(x[0], x[1], x[2]);
  b.Radius = x[3];
  b.Velocity = glm::vec3(u[0], u[1], u[2]);
  b.Spare = u[3];
  return b;
}

// The first thing a sub-step does for a ball whose clearance bound (Spare) does not cover
// its free motion is one evaluation at its centre; when that distance does cover the
// motion, the ball moves freely and the step ends. Evaluating those centres here as one
// batch and storing the distance as the bound gives the step exactly that outcome: its
// free-motion branch computes the same position, velocity and new bound from it. Balls
// whose distance does not cover the motion take the full step, which is handed the
// distance (known[i], centre[i]) instead of evaluating it again, and sets its own bound.
// void: the SDF moved, every bound is void and every centre is evaluated, so the reach of
// the free motion is not needed here (the step computes it).
void SeedClearanceBounds(const vtkSDFNode* node,
  const sdftrace::particles::SDFParticleParameters& k, const float* pr, float* vs, int n,
  bool void_, bool* known, float* centre)
{
  using namespace sdftrace::particles;
  glm::vec3 centres[vtkSDFNode::MaximumBatchSize];
  float distances[vtkSDFNode::MaximumBatchSize];
  int which[vtkSDFNode::MaximumBatchSize];
  int m = 0;
  for (int i = 0; i < n; ++i)
  {
    known[i] = false;
    const SDFParticle b = LoadBall(pr + 4 * i, vs + 4 * i);
    if (!(b.Radius > 0.0f) || (!void_ && b.Spare >= sdfParticleFreeReach(b, k)))
    {
      continue;
    }
    centres[m] = b.Position;
    which[m] = i;
    ++m;
  }
  node->EvaluateBatch(centres, distances, m);
  for (int j = 0; j < m; ++j)
  {
    const int i = which[j];
    const float d = distances[j] * k.InvLipschitz - pr[4 * i + 3];
    vs[4 * i + 3] = d;
    known[i] = true;
    centre[i] = d;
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
  // A changed SDF voids the clearance bounds: the batched evaluation below replaces every
  // one of them, so the step itself is told nothing changed.
  k.SDFChanged = 0;
  const bool voidBounds = s.SDFChanged;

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
          for (vtkIdType chunk = begin; chunk < end; chunk += vtkSDFNode::MaximumBatchSize)
          {
            const vtkIdType chunkEnd =
              std::min<vtkIdType>(end, chunk + vtkSDFNode::MaximumBatchSize);
            bool known[vtkSDFNode::MaximumBatchSize];
            float centre[vtkSDFNode::MaximumBatchSize];
            SeedClearanceBounds(node, k, pr + 4 * chunk, vs + 4 * chunk,
              static_cast<int>(chunkEnd - chunk), voidBounds, known, centre);
            for (vtkIdType i = chunk; i < chunkEnd; ++i)
            {
              float* x = pr + 4 * i;
              float* u = vs + 4 * i;
              const SDFParticle b =
                sdfParticleStepFrom(LoadBall(x, u), k, known[i - chunk], centre[i - chunk]);
              x[0] = b.Position.x;
              x[1] = b.Position.y;
              x[2] = b.Position.z;
              x[3] = b.Radius;
              u[0] = b.Velocity.x;
              u[1] = b.Velocity.y;
              u[2] = b.Velocity.z;
              u[3] = b.Spare;
            }
          }
        });
      if (s.BallCollisions)
      {
        this->Collisions.Resolve(this->Balls, node, k.InvLipschitz, s);
      }
    });
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFParticleCPUSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Backend: " << GetEffectiveBackend() << "\n";
}
