#include "vtkSDFParticleCollisions.h"

#include "vtkSDFNode.h"
#include "vtkSDFParticleShared.h" // the step's push-out, with sdfMap on the node
#include "vtkSMPTools.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <utility>

namespace sdftrace
{
namespace particles
{
namespace
{
using namespace glm;
#define SDF_PARTICLE_BALL_APPLY
#include "sdfParticleCollide.glsl"
}
}
}

namespace
{
using sdftrace::particles::State;

// The largest radius of the balls: cells are twice as wide, so balls in contact are in
// neighbouring cells.
float LargestRadius(const State& state)
{
  float r = 0.0f;
  for (vtkIdType i = 0; i < state.GetNumberOfBalls(); ++i)
  {
    r = std::max(r, state.PositionRadius[4 * i + 3]);
  }
  return r;
}

glm::vec3 Centre(const float* x)
{
  return glm::vec3(x[0], x[1], x[2]);
}
}

//------------------------------------------------------------------------------
void vtkSDFParticleCollisions::Resolve(State& state, const vtkSDFNode* sdf, float invLipschitz,
  const sdftrace::particles::Settings& settings)
{
  this->Node = sdf;
  this->InvLipschitz = invLipschitz;
  this->Restitution = settings.BallRestitution;
  this->PushOutIterations = settings.PushOutIterations;
  const int iterations = settings.BallCollisionIterations;
  const float r = LargestRadius(state);
  if (state.GetNumberOfBalls() < 2 || !(r > 0.0f) || iterations < 1)
  {
    return;
  }
  const float invCell = 1.0f / (2.0f * r);
  this->Sort(state, invCell);
  for (int it = 0; it < iterations; ++it)
  {
    this->Pass(state, this->Next, invCell);
    std::swap(state, this->Next);
  }
}

//------------------------------------------------------------------------------
void vtkSDFParticleCollisions::Sort(const State& state, float invCell)
{
  using namespace sdftrace::particles;
  const auto n = static_cast<size_t>(state.GetNumberOfBalls());
  this->Keys.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    this->Keys[i] =
      sdfParticleCellKey(sdfParticleCell(Centre(&state.PositionRadius[4 * i]), invCell));
  }
  // A counting sort by the 24-bit key, 8 bits at a time from the lowest: stable, so the
  // balls of a cell keep the order of their indices.
  this->Order.resize(n);
  this->Scratch.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    this->Order[i] = static_cast<uint32_t>(i);
  }
  for (int shift = 0; shift < 24; shift += 8)
  {
    std::array<size_t, 257> start{};
    for (size_t i = 0; i < n; ++i)
    {
      ++start[((static_cast<uint32_t>(this->Keys[this->Order[i]]) >> shift) & 0xFFu) + 1];
    }
    for (size_t d = 1; d < start.size(); ++d)
    {
      start[d] += start[d - 1];
    }
    for (size_t i = 0; i < n; ++i)
    {
      const uint32_t b = this->Order[i];
      this->Scratch[start[(static_cast<uint32_t>(this->Keys[b]) >> shift) & 0xFFu]++] = b;
    }
    std::swap(this->Order, this->Scratch);
  }
  this->SortedKeys.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    this->SortedKeys[i] = this->Keys[this->Order[i]];
  }
}

//------------------------------------------------------------------------------
template <typename F>
void vtkSDFParticleCollisions::ForEachPair(
  const State& state, vtkIdType i, float invCell, F&& f) const
{
  using namespace sdftrace::particles;
  const float* pr = state.PositionRadius.data();
  const float* vs = state.VelocitySpare.data();
  const auto n = static_cast<vtkIdType>(this->SortedKeys.size());
  const float* keys = this->SortedKeys.data();
  const vec3 p = Centre(pr + 4 * i);
  const vec3 v = Centre(vs + 4 * i);
  const vec3 cell = sdfParticleCell(p, invCell);
  // The 27 cells in the order of the GPU pass (rows of three along x), each cell's balls
  // by index.
  for (int dz = -1; dz <= 1; ++dz)
  {
    for (int dy = -1; dy <= 1; ++dy)
    {
      // The row's three cells, as one run of keys unless the row wraps.
      const float first = sdfParticleCellKey(cell + vec3(-1, dy, dz));
      const bool joined = sdfParticleCellKey(cell + vec3(1, dy, dz)) == first + 2.0f;
      for (int dx = -1; dx <= (joined ? -1 : 1); ++dx)
      {
        const float lo = joined ? first : sdfParticleCellKey(cell + vec3(dx, dy, dz));
        const float hi = joined ? first + 2.0f : lo;
        for (const float* s = std::lower_bound(keys, keys + n, lo); s != keys + n && *s <= hi; ++s)
        {
          const vtkIdType j = this->Order[s - keys];
          if (j != i)
          {
            f(j,
              sdfParticleBallPairOf(p, v, pr[4 * i + 3], Centre(pr + 4 * j), Centre(vs + 4 * j),
                pr[4 * j + 3], i < j ? 1.0f : -1.0f));
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkSDFParticleCollisions::Pass(const State& from, State& to, float invCell)
{
  using namespace sdftrace::particles;
  const vtkIdType n = from.GetNumberOfBalls();
  if (to.GetNumberOfBalls() != n)
  {
    to.Resize(n);
  }
  this->Counts.resize(static_cast<size_t>(n));
  float* counts = this->Counts.data();
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        float c = 0.0f;
        this->ForEachPair(from, i, invCell,
          [&](vtkIdType, const SDFParticleBallPair& q) { c = sdfParticleBallCount(c, q); });
        counts[i] = c;
      }
    });
  const float* pr = from.PositionRadius.data();
  const float* vs = from.VelocitySpare.data();
  float* prOut = to.PositionRadius.data();
  float* vsOut = to.VelocitySpare.data();
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      SetCurrentNode(this->Node);
      for (vtkIdType i = begin; i < end; ++i)
      {
        SDFParticleBallResponse c = sdfParticleBallNone();
        this->ForEachPair(from, i, invCell,
          [&](vtkIdType j, const SDFParticleBallPair& q)
          { c = sdfParticleBallRespond(c, q, counts[i], counts[j], this->Restitution); });
        SDFParticle b;
        b.Position = Centre(pr + 4 * i);
        b.Radius = pr[4 * i + 3];
        b.Velocity = Centre(vs + 4 * i);
        b.Spare = vs[4 * i + 3];
        b = sdfParticleBallApply(b, c, this->InvLipschitz, this->PushOutIterations);
        prOut[4 * i] = b.Position.x;
        prOut[4 * i + 1] = b.Position.y;
        prOut[4 * i + 2] = b.Position.z;
        prOut[4 * i + 3] = b.Radius;
        vsOut[4 * i] = b.Velocity.x;
        vsOut[4 * i + 1] = b.Velocity.y;
        vsOut[4 * i + 2] = b.Velocity.z;
        vsOut[4 * i + 3] = b.Spare;
      }
    });
}
