/**
 * @file   vtkSDFParticleShared.h
 * @brief  The shared particle step (Shaders/particles/sdfParticleStep.glsl) compiled as
 *         C++ with GLM, with `sdfMap` bound to a node's Evaluate().
 *
 * Included by vtkSDFParticleCPUSimulator.cxx only (not installed). The GLSL calls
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

#include "sdfParticleStep.glsl"

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}
}
}

#endif
