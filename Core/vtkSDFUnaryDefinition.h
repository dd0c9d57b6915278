/**
 * @file   vtkSDFUnaryDefinition.h
 * @brief  Defines the parts a unary node subclass shares with the others (not installed).
 *
 * vtkSDFUnaryPointBatchMacro and vtkSDFUnaryDistanceBatchMacro define MapPoints() and
 * MapDistances() as loops over a batch's lanes of the class's own MapPoint() and
 * MapDistance(), called by name so that they inline and the loops vectorise
 * (sdftrace::ForLanes). vtkSDFUnaryDistanceFunctionMacro defines the whole of a
 * node whose map is a shared function f(d, k) of Shaders/sdf and of its one parameter k,
 * which moves the surface out by at most k (vtkSDFRound, vtkSDFOnion): MapDistance()
 * calls sdftrace::glsl::f, DistanceGLSL() calls f by name, so one token names both;
 * ComputeBounds() is the child's box grown by k; PrintSelf() adds nothing to the
 * superclass's.
 */
#ifndef vtkSDFUnaryDefinition_h
#define vtkSDFUnaryDefinition_h

#include "vtkObjectFactory.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFLanes.h"
#include "vtkSDFNodeUtilities.h"
#include "vtkSDFShared.h"
#include "vtkSDFUnaryNode.h"

#include <string>

namespace sdftrace
{
/**
 * The box of a unary node's child, after the node's Update(); false when the node has no
 * child or the child is unbounded.
 */
inline bool ComputeChildBounds(vtkSDFUnaryNode* node, double b[6])
{
  node->Update();
  return node->GetNumberOfChildren() > 0 && node->GetChild(0)->ComputeBounds(b);
}
}

#define vtkSDFUnaryPointBatchMacro(thisClass)                                                      \
  void thisClass::MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const           \
  {                                                                                                \
    sdftrace::ForLanes(                                                                            \
      [&]()                                                                                        \
      {                                                                                            \
        for (int i = 0; i < n; ++i)                                                                \
        {                                                                                          \
          q.Set(i, this->thisClass::MapPoint(p.Get(i)));                                           \
        }                                                                                          \
      });                                                                                          \
  }

#define vtkSDFUnaryDistanceBatchMacro(thisClass)                                                   \
  void thisClass::MapDistances(float* d, const vtkSDFPointBatch& p, int n) const                   \
  {                                                                                                \
    sdftrace::ForLanes(                                                                            \
      [&]()                                                                                        \
      {                                                                                            \
        float* __restrict out = d;                                                                 \
        for (int i = 0; i < n; ++i)                                                                \
        {                                                                                          \
          out[i] = this->thisClass::MapDistance(out[i], p.Get(i));                                 \
        }                                                                                          \
      });                                                                                          \
  }

#define vtkSDFUnaryDistanceFunctionMacro(thisClass, function)                                      \
  float thisClass::MapDistance(float d, const glm::vec3&) const                                    \
  {                                                                                                \
    return sdftrace::glsl::function(d, this->PackedFloat(0));                                      \
  }                                                                                                \
  std::string thisClass::DistanceGLSL(vtkSDFGLSLWriter* w, int o)                                  \
  {                                                                                                \
    return #function "(d, " + w->Uniform(o) + ")";                                                 \
  }                                                                                                \
  bool thisClass::ComputeBounds(double b[6])                                                       \
  {                                                                                                \
    if (!sdftrace::ComputeChildBounds(this, b))                                                    \
    {                                                                                              \
      return false;                                                                                \
    }                                                                                              \
    sdftrace::PadBox(b, this->PackedFloat(0));                                                     \
    return true;                                                                                   \
  }                                                                                                \
  void thisClass::PrintSelf(ostream& os, vtkIndent indent)                                         \
  {                                                                                                \
    this->Superclass::PrintSelf(os, indent);                                                       \
  }                                                                                                \
  vtkSDFUnaryDistanceBatchMacro(thisClass)

/**
 * The bounds side of a deformation bounded by a region (vtkSDFBend, vtkSDFTwist): its
 * packed block holds the region's min and max at loAt and hiAt and the map's Lipschitz
 * constant over the region at lipschitzAt. Defines GetLocalLipschitz(), ComputeBounds()
 * (the region, when there is a child) and PrintSelf().
 */
#define vtkSDFUnaryRegionBoundsMacro(thisClass, loAt, hiAt, lipschitzAt)                           \
  double thisClass::GetLocalLipschitz()                                                            \
  {                                                                                                \
    this->Update();                                                                                \
    return this->PackedFloat(lipschitzAt);                                                         \
  }                                                                                                \
  bool thisClass::ComputeBounds(double b[6])                                                       \
  {                                                                                                \
    this->Update();                                                                                \
    if (this->Children.empty())                                                                    \
    {                                                                                              \
      return false;                                                                                \
    }                                                                                              \
    sdftrace::SetBox(b, this->PackedVec3(loAt), this->PackedVec3(hiAt));                           \
    return true;                                                                                   \
  }                                                                                                \
  void thisClass::PrintSelf(ostream& os, vtkIndent indent)                                         \
  {                                                                                                \
    this->Superclass::PrintSelf(os, indent);                                                       \
    os << indent << "LocalLipschitz: " << this->GetLocalLipschitz() << "\n";                       \
  }

/**
 * The whole distance side of such a deformation (vtkSDFBend): the bounds side and, with the
 * inverse of the constant at inverseAt, MapDistance() and DistanceGLSL() (sdfClampToRegion
 * of the divided distance, so that outside the region the value is the child's bound there).
 */
#define vtkSDFUnaryRegionMapMacro(thisClass, loAt, hiAt, lipschitzAt, inverseAt)                   \
  vtkSDFUnaryRegionBoundsMacro(thisClass, loAt, hiAt, lipschitzAt) float thisClass::MapDistance(   \
    float d, const glm::vec3& p) const                                                             \
  {                                                                                                \
    return sdftrace::glsl::sdfClampToRegion(                                                       \
      d * this->PackedFloat(inverseAt), p, this->PackedVec3(loAt), this->PackedVec3(hiAt), 1.0f);  \
  }                                                                                                \
  std::string thisClass::DistanceGLSL(vtkSDFGLSLWriter* w, int o)                                  \
  {                                                                                                \
    return "sdfClampToRegion(d * " + w->Uniform(o + inverseAt) + ", p, " +                         \
      w->UniformVec3(o + loAt) + ", " + w->UniformVec3(o + hiAt) + ", 1.0f)";                      \
  }

#endif
