/**
 * @file   vtkSDFPrimitiveDefinition.h
 * @brief  Defines a primitive class from its declaration (not installed).
 *
 * vtkSDFPrimitiveDefinitionMacro(vtkSDFTorus, sdfTorus, declaration) gives the class its
 * New(), its constructor (which declares the parameters) and its Evaluate() and
 * EvaluateLanes(), which call sdftrace::glsl::sdfTorus, the shared function compiled as
 * C++, with the packed parameters unpacked in call order. The GLSL side calls the same
 * function by name (vtkSDFPrimitive::WriteGLSL), so one token names both.
 */
#ifndef vtkSDFPrimitiveDefinition_h
#define vtkSDFPrimitiveDefinition_h

#include "vtkObjectFactory.h"
#include "vtkSDFLanes.h"
#include "vtkSDFPrimitive.h"
#include "vtkSDFShared.h"

#include <array>
#include <utility>
#include <vector>

namespace sdftrace
{
/** How a shared function's argument of type T is read from the packed floats. */
template <typename T>
struct PackedArgument;

template <>
struct PackedArgument<float>
{
  static constexpr int Size = 1;
  static float Read(const float* v) { return v[0]; }
};

template <>
struct PackedArgument<glm::vec3>
{
  static constexpr int Size = 3;
  static glm::vec3 Read(const float* v) { return glm::vec3(v[0], v[1], v[2]); }
};

/** A shared primitive function `float f(vec3 p, A...)` called with packed arguments. */
template <typename Signature>
struct SharedPrimitive;

template <typename... A>
struct SharedPrimitive<float (*)(glm::vec3, A...)>
{
  using Pointer = float (*)(glm::vec3, A...);

  static std::vector<int> ArgumentSizes() { return { PackedArgument<A>::Size... }; }

  /** Where each argument starts in the packed block. */
  static constexpr std::array<int, sizeof...(A)> Offsets()
  {
    std::array<int, sizeof...(A)> offsets{};
    const int sizes[] = { PackedArgument<A>::Size... };
    int at = 0;
    for (size_t i = 0; i < sizeof...(A); ++i)
    {
      offsets[i] = at;
      at += sizes[i];
    }
    return offsets;
  }

  template <Pointer F, size_t... I>
  static float CallAt(const glm::vec3& p, const float* v, std::index_sequence<I...>)
  {
    constexpr std::array<int, sizeof...(A)> offsets = Offsets();
    return F(p, PackedArgument<A>::Read(v + offsets[I])...);
  }

  template <Pointer F>
  static float Call(const glm::vec3& p, const float* v)
  {
    return CallAt<F>(p, v, std::index_sequence_for<A...>{});
  }
};
}

template <typename Shared, typename Shared::Pointer Function>
void vtkSDFPrimitive::CallLanes(const vtkSDFPointBatch& p, float* d, int n) const
{
  const float* v = this->Packed.data();
  const bool centered = this->Centered;
  sdftrace::ForLanes(
    [&]()
    {
      float* __restrict out = d;
      if (centered)
      {
        const glm::vec3 c(v[0], v[1], v[2]);
        for (int i = 0; i < n; ++i)
        {
          out[i] = Shared::template Call<Function>(p.Get(i) - c, v + 3);
        }
        return;
      }
      for (int i = 0; i < n; ++i)
      {
        out[i] = Shared::template Call<Function>(p.Get(i), v);
      }
    });
}

#define vtkSDFPrimitiveDefinitionMacro(thisClass, function, declaration)                           \
  vtkStandardNewMacro(thisClass);                                                                  \
  using thisClass##Shared = sdftrace::SharedPrimitive<decltype(&sdftrace::glsl::function)>;        \
  thisClass::thisClass()                                                                           \
    : vtkSDFPrimitive(declaration, #function, thisClass##Shared::ArgumentSizes())                  \
  {                                                                                                \
  }                                                                                                \
  float thisClass::Evaluate(const glm::vec3& p) const                                              \
  {                                                                                                \
    return this->Call<thisClass##Shared, &sdftrace::glsl::function>(p);                            \
  }                                                                                                \
  void thisClass::EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const                  \
  {                                                                                                \
    this->CallLanes<thisClass##Shared, &sdftrace::glsl::function>(p, d, n);                        \
  }

#endif
