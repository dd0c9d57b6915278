/**
 * @class   vtkSDFParticleCollisions
 * @brief   CPU reference of the ball-ball collisions: a cell list (counting sort of the
 *          balls by cell) and Jacobi passes of the shared pair response
 *          (Shaders/particles/sdfParticleCollide.glsl).
 *
 * Private to SDFTrace::Particles (vtkSDFParticleCPUSimulator, after the SDF step when
 * Settings::BallCollisions is on). Input: the State after the step. Output: the same State
 * with overlaps resolved and approach velocities exchanged. The cells are cubes of the
 * largest ball diameter, built once per call from the centres the call starts with; each
 * of the passes counts every ball's approaching pairs, then computes its correction, both
 * from the previous pass's state (vtkSMPTools, on the caller's backend), so the result
 * does not depend on the threads.
 * The GPU pass (vtkSDFParticleGPUCollisions) runs the same cells, the same passes and the
 * same pair response on the texels.
 */
#ifndef vtkSDFParticleCollisions_h
#define vtkSDFParticleCollisions_h

#include "vtkSDFParticleState.h" // State

#include <cstdint> // uint32_t
#include <vector>  // std::vector

class vtkSDFNode;

class vtkSDFParticleCollisions
{
public:
  /**
   * Resolves the contacts of the balls of state in settings.BallCollisionIterations Jacobi
   * passes; a ball moved into sdf (Update()d, distances times invLipschitz) is pushed out.
   */
  void Resolve(sdftrace::particles::State& state, const vtkSDFNode* sdf, float invLipschitz,
    const sdftrace::particles::Settings& settings);

private:
  // The balls sorted by cell key (stable: by index within a key), and their keys.
  void Sort(const sdftrace::particles::State& state, float invCell);
  // One Jacobi pass from `from` into `to`: the contact counts, then the responses.
  void Pass(const sdftrace::particles::State& from, sdftrace::particles::State& to, float invCell);
  // Calls f(j, pair) for each ball j != i in the 27 cells around ball i.
  template <typename F>
  void ForEachPair(
    const sdftrace::particles::State& state, vtkIdType i, float invCell, F&& f) const;

  std::vector<uint32_t> Order, Scratch; // ball indices by cell
  std::vector<float> Keys;              // the cell key of each ball
  std::vector<float> SortedKeys;        // Keys in Order
  std::vector<float> Counts;            // approaching pairs per ball
  sdftrace::particles::State Next;
  const vtkSDFNode* Node = nullptr;
  float InvLipschitz = 1.0f, Restitution = 0.5f;
  int PushOutIterations = 0;
};

#endif
