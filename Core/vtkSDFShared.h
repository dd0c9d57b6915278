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
using namespace glm;
#include "sdfPrimitives.glsl"

#include "sdfOperators.glsl"

#include "sdfDeform.glsl"
}
}

#endif
