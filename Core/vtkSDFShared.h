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
