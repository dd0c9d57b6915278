/**
 * @file   vtkSDFFoldDefinition.h
 * @brief  Defines the evaluation of a fold family from its shared operators (not installed).
 *
 * A family's .cxx lists its operators once, in the order of its Operation enum, as
 * `sdftrace::FoldOperators<vtkSDFSmoothBoolean, SharedFold<&sdfSmoothUnion,
 * &sdfSmoothUnionC>, ...>`; vtkSDFFoldDefinitionMacro then defines Evaluate(),
 * CombineColor(), CombineBatch() and CombineScattered() by one switch on the operation outside the
 * loops, each case calling its shared function by name so that it inlines (and CombineBatch()
 * vectorises, sdftrace::ForLanes). The GLSL side calls the
 * same functions by the names of the family's Operator table.
 */
#ifndef vtkSDFFoldDefinition_h
#define vtkSDFFoldDefinition_h

#include "vtkSDFFoldNode.h"
#include "vtkSDFLanes.h"
#include "vtkSDFShared.h"

#include <utility>

namespace sdftrace
{
/** A shared operator and its colour variant, with or without the node's parameter k. */
template <auto F, auto C>
struct SharedFold
{
  static float Combine(float a, float b, float k)
  {
    if constexpr (std::is_invocable_v<decltype(F), float, float, float>)
    {
      return F(a, b, k);
    }
    else
    {
      (void)k;
      return F(a, b);
    }
  }
  static glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b, float k)
  {
    if constexpr (std::is_invocable_v<decltype(C), glm::vec4, glm::vec4, float>)
    {
      return C(a, b, k);
    }
    else
    {
      (void)k;
      return C(a, b);
    }
  }
};

/** Calls visit(Op{}) with the SharedFold of operation `i` (0 for an unknown one). */
template <typename... Ops>
struct FoldOperators
{
  template <typename Visitor>
  static auto Visit(int i, Visitor&& visit)
  {
    return VisitFrom<0, Ops...>(i, visit);
  }

private:
  template <int I, typename First, typename... Rest, typename Visitor>
  static auto VisitFrom(int i, Visitor& visit)
  {
    if constexpr (sizeof...(Rest) == 0)
    {
      (void)i;
      return visit(First{});
    }
    else
    {
      return i == I ? visit(First{}) : VisitFrom<I + 1, Rest...>(i, visit);
    }
  }
};
}

/** Defines a fold family's evaluation; `operators` is its sdftrace::FoldOperators type. */
#define vtkSDFFoldDefinitionMacro(thisClass, operators)                                            \
  float thisClass::Evaluate(const glm::vec3& p) const                                              \
  {                                                                                                \
    const float k = this->OperatorParameter();                                                     \
    return operators::Visit(this->Operation,                                                       \
      [&](auto op)                                                                                 \
      {                                                                                            \
        return this->FoldEvaluate(                                                                 \
          p, [k](float a, float b) { return decltype(op)::Combine(a, b, k); });                    \
      });                                                                                          \
  }                                                                                                \
  glm::vec4 thisClass::CombineColor(const glm::vec4& a, const glm::vec4& b) const                  \
  {                                                                                                \
    const float k = this->OperatorParameter();                                                     \
    return operators::Visit(                                                                       \
      this->Operation, [&](auto op) { return decltype(op)::CombineColor(a, b, k); });              \
  }                                                                                                \
  void thisClass::CombineBatch(float* a, const float* b, int n) const                              \
  {                                                                                                \
    const float k = this->OperatorParameter();                                                     \
    operators::Visit(this->Operation,                                                              \
      [&](auto op)                                                                                 \
      {                                                                                            \
        sdftrace::ForLanes(                                                                        \
          [&]()                                                                                    \
          {                                                                                        \
            float* __restrict x = a;                                                               \
            const float* __restrict y = b;                                                         \
            for (int i = 0; i < n; ++i)                                                            \
            {                                                                                      \
              x[i] = decltype(op)::Combine(x[i], y[i], k);                                         \
            }                                                                                      \
          });                                                                                      \
        return 0;                                                                                  \
      });                                                                                          \
  }                                                                                                \
  void thisClass::CombineScattered(                                                                \
    float* __restrict a, const float* __restrict b, const unsigned char* index, int m) const       \
  {                                                                                                \
    const float k = this->OperatorParameter();                                                     \
    operators::Visit(this->Operation,                                                              \
      [&](auto op)                                                                                 \
      {                                                                                            \
        for (int j = 0; j < m; ++j)                                                                \
        {                                                                                          \
          a[index[j]] = decltype(op)::Combine(a[index[j]], b[j], k);                               \
        }                                                                                          \
        return 0;                                                                                  \
      });                                                                                          \
  }

#endif
