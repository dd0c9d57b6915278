/**
 * @file   vtkSDFParticleState.h
 * @brief  The state of a ball simulation and the settings of one step, as the filter
 *         hands them to its simulators (private to SDFTrace::Particles).
 *
 * The layout is the GPU's: two RGBA float blocks, one texel per ball, (centre, radius)
 * and (velocity, spare), so the CPU reference and the textures share one copy format.
 */
#ifndef vtkSDFParticleState_h
#define vtkSDFParticleState_h

#include "vtkType.h" // vtkIdType

#include <cstddef> // size_t
#include <cstdint> // uint32_t
#include <vector>  // std::vector

namespace sdftrace
{
namespace particles
{

/** Balls as two interleaved RGBA blocks of floats. */
struct State
{
  std::vector<float> PositionRadius; // x, y, z, radius per ball
  std::vector<float> VelocitySpare;  // vx, vy, vz, clearance bound (0: unknown) per ball

  vtkIdType GetNumberOfBalls() const
  {
    return static_cast<vtkIdType>(this->PositionRadius.size() / 4);
  }
  size_t GetMemorySize() const
  {
    return (this->PositionRadius.size() + this->VelocitySpare.size()) * sizeof(float);
  }
  void Resize(vtkIdType n)
  {
    this->PositionRadius.assign(static_cast<size_t>(n) * 4, 0.0f);
    this->VelocitySpare.assign(static_cast<size_t>(n) * 4, 0.0f);
  }
};

/**
 * Spreads the low 10 bits of v to every third bit: one axis of a 30-bit Morton code, for
 * ordering balls so that neighbours in memory are neighbours in space.
 */
inline uint32_t Spread3(uint32_t v)
{
  v &= 0x3FFu;
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

/**
 * The 30-bit Morton code of the point x within the box lo..hi (clamped to it, 10 bits per
 * axis), to sort balls along a Z curve.
 */
inline uint32_t MortonCode(const float x[3], const double lo[3], const double hi[3])
{
  uint32_t code = 0;
  for (int c = 0; c < 3; ++c)
  {
    const double len = hi[c] - lo[c];
    const double u = len > 0.0 ? (x[c] - lo[c]) / len : 0.0;
    const double clamped = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
    code |= Spread3(static_cast<uint32_t>(clamped * 1023.0)) << c;
  }
  return code;
}

/** Parameters of one time step (the SDF comes separately). */
struct Settings
{
  float Gravity[3] = { 0.0f, -9.81f, 0.0f };
  float SubStepLength = 1.0f / 240.0f; // TimeStep / SubSteps
  int SubSteps = 4;
  float Restitution = 0.5f;
  float Friction = 0.3f;
  float Damping = 0.0f;
  int PushOutIterations = 8;
  /** The SDF differs from the last step's: the clearance bounds cached per ball are void. */
  bool SDFChanged = true;
  /** Ball-ball collisions after the step (sdfParticleCollide.glsl): on or off. */
  bool BallCollisions = false;
  float BallRestitution = 0.5f;
  int BallCollisionIterations = 4; // Jacobi passes per step
};

}
}

#endif
