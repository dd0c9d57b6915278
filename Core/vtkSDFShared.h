/**
 * @file   vtkSDFShared.h
 * @brief  The shared GLSL definitions (Shaders/sdf) compiled as C++ with GLM.
 *
 * Included by the node classes' .cxx files only (not installed): the functions live in
 * namespace sdftrace::glsl so that GLSL built-ins resolve to GLM's.
 */
#ifndef vtkSDFShared_h
#define vtkSDFShared_h

#include <glm/glm.hpp>

namespace sdftrace
{
namespace glsl
{
// The shared files define plain (non-inline) functions, which GLSL needs; an unnamed
// namespace gives each including .cxx its own copy so they do not collide at link time.
namespace
{
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
using namespace glm;
using glm::clamp;
using glm::max;
using glm::min;

// Component-wise min, max and clamp of vec2 and vec3 with GLM's results ((y < x) ? y : x
// and (x < y) ? y : x per component), as plain selects: GLM's go through a function
// pointer per component, which leaves branches in a loop over batch lanes and stops the
// vectoriser. Being non-templates, they are chosen over GLM's for these types.
inline vec2 min(const vec2& x, const vec2& y)
{
  return vec2(y.x < x.x ? y.x : x.x, y.y < x.y ? y.y : x.y);
}
inline vec3 min(const vec3& x, const vec3& y)
{
  return vec3(y.x < x.x ? y.x : x.x, y.y < x.y ? y.y : x.y, y.z < x.z ? y.z : x.z);
}
inline vec2 max(const vec2& x, const vec2& y)
{
  return vec2(x.x < y.x ? y.x : x.x, x.y < y.y ? y.y : x.y);
}
inline vec3 max(const vec3& x, const vec3& y)
{
  return vec3(x.x < y.x ? y.x : x.x, x.y < y.y ? y.y : x.y, x.z < y.z ? y.z : x.z);
}
inline vec3 clamp(const vec3& x, const vec3& lo, const vec3& hi)
{
  return min(max(x, lo), hi);
}

#include "sdfPrimitives.glsl"

#include "sdfOperators.glsl"

#include "sdfDeform.glsl"
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
}
}
}

#endif
