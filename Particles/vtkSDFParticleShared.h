/**
 * @file   vtkSDFParticleShared.h
 * @brief  The shared particle step (Shaders/particles/sdfParticleStep.glsl) compiled as
 *         C++ with GLM, with `sdfMap` bound to a node's Evaluate().
 *
 * Included by vtkSDFParticleCPUSimulator.cxx and vtkSDFParticleCollisions.cxx (not
 * installed). The GLSL calls
 * `sdfMap(p)`; here it evaluates the node that the calling thread set with
 * SetCurrentNode(): vtkSDFNode::Evaluate is thread-safe after Update(), and a
 * thread-local pointer keeps two simulations on different threads apart.
 */
#ifndef vtkSDFParticleShared_h
#define vtkSDFParticleShared_h

#include "vtkSDFNode.h"

#include <glm/glm.hpp>

namespace sdftrace
{
namespace particles
{
namespace
{
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#endif
using namespace glm;

thread_local const vtkSDFNode* CurrentNode = nullptr;

inline void SetCurrentNode(const vtkSDFNode* node)
{
  CurrentNode = node;
}

// The GLSL side's sdfMap is the emitted scene; this is the same tree on the CPU.
inline float sdfMap(vec3 p)
{
  return CurrentNode->Evaluate(p);
}

// The four corners of a tetrahedral difference as one batch: one virtual call per node
// instead of four. The same points and arithmetic as the shared default, so the same values.
#define SDF_PARTICLE_DIFFERENCES
vec3 sdfParticleCorner(vec3 p, float e, int i);
vec3 sdfParticleGradient(float f0, float f1, float f2, float f3);
inline vec3 sdfParticleDifferences(vec3 p, float e)
{
  const vec3 points[4] = { sdfParticleCorner(p, e, 0), sdfParticleCorner(p, e, 1),
    sdfParticleCorner(p, e, 2), sdfParticleCorner(p, e, 3) };
  float d[4];
  CurrentNode->EvaluateBatch(points, d, 4);
  return sdfParticleGradient(d[0], d[1], d[2], d[3]);
}

// The corners and q as one batch of five.
inline vec4 sdfParticleDifferencesAndValue(vec3 p, float e, vec3 q)
{
  const vec3 points[5] = { sdfParticleCorner(p, e, 0), sdfParticleCorner(p, e, 1),
    sdfParticleCorner(p, e, 2), sdfParticleCorner(p, e, 3), q };
  float d[5];
  CurrentNode->EvaluateBatch(points, d, 5);
  return vec4(sdfParticleGradient(d[0], d[1], d[2], d[3]), d[4]);
}

#include "sdfParticleStep.glsl"

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}
}
}

#endif
