/**
 * @class   vtkSDFUnaryNode
 * @brief   Base of nodes with one child: a domain map, then a map of the distance.
 *
 * value(p) = MapDistance(child(MapPoint(p)), p). Transforms and deformations map the
 * point (the inverse transform applied to the domain); rounding, onion and
 * scale map the distance, and the maps that are not isometries divide it by their own
 * Lipschitz constant (GetLocalLipschitz()), so a 1-Lipschitz child gives a 1-Lipschitz
 * value. Subclasses give both maps twice, in C++ and as GLSL, from the
 * same shared functions of Shaders/sdf.
 */
#ifndef vtkSDFUnaryNode_h
#define vtkSDFUnaryNode_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

/**
 * Evaluate() for a subclass, its own MapPoint() and MapDistance() called by name so that
 * they inline: a unary node then costs one virtual call (its child's) instead of three.
 * The same arithmetic as vtkSDFUnaryNode::Evaluate, so the same values.
 */
#ifdef __VTK_WRAP__
#define vtkSDFUnaryEvaluateMacro(thisClass)
#else
#define vtkSDFUnaryEvaluateMacro(thisClass)                                                        \
  float Evaluate(const glm::vec3& p) const override                                                \
  {                                                                                                \
    return this->thisClass::MapDistance(                                                           \
      this->Children[0]->Evaluate(this->thisClass::MapPoint(p)), p);                               \
  }
#endif

/**
 * The skeleton of a unary node class of JSON type `type` (vtkSDFNodeClassMacro, PrintSelf,
 * GetNodeType, ComputeBounds, Evaluate). The maps it overrides are declared by
 * vtkSDFUnaryPointMapMacro and vtkSDFUnaryDistanceMapMacro.
 */
#define vtkSDFUnaryNodeMacro(thisClass, type)                                                      \
  vtkSDFNodeClassMacro(thisClass, vtkSDFUnaryNode);                                                \
                                                                                                   \
public:                                                                                            \
  void PrintSelf(ostream& os, vtkIndent indent) override;                                          \
  const char* GetNodeType() override                                                               \
  {                                                                                                \
    return type;                                                                                   \
  }                                                                                                \
  bool ComputeBounds(double bounds[6]) override;                                                   \
  vtkSDFUnaryEvaluateMacro(thisClass)

/** Declares the overrides of the point map: MapPoint, MapPoints and PointGLSL. */
#ifdef __VTK_WRAP__
#define vtkSDFUnaryPointMapMacro()                                                                 \
protected:                                                                                         \
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override
#else
#define vtkSDFUnaryPointMapMacro()                                                                 \
protected:                                                                                         \
  glm::vec3 MapPoint(const glm::vec3& p) const override;                                           \
  void MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const override;            \
  std::string PointGLSL(vtkSDFGLSLWriter* w, int o) override
#endif

/** Declares the overrides of the distance map: MapDistance, MapDistances and DistanceGLSL. */
#ifdef __VTK_WRAP__
#define vtkSDFUnaryDistanceMapMacro()                                                              \
protected:                                                                                         \
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override
#else
#define vtkSDFUnaryDistanceMapMacro()                                                              \
protected:                                                                                         \
  float MapDistance(float d, const glm::vec3& p) const override;                                   \
  void MapDistances(float* d, const vtkSDFPointBatch& p, int n) const override;                    \
  std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o) override
#endif

class SDFTRACECORE_EXPORT vtkSDFUnaryNode : public vtkSDFNode
{
public:
  vtkTypeMacro(vtkSDFUnaryNode, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int GetMinimumNumberOfChildren() override { return 1; }
  int GetMaximumNumberOfChildren() override { return 1; }

  /** Convenience: sets the only child. */
  void SetInput(vtkSDFNode* child) { this->SetChild(0, child); }

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override;
#endif

protected:
  vtkSDFUnaryNode();
  ~vtkSDFUnaryNode() override;

#ifndef __VTK_WRAP__
  virtual glm::vec3 MapPoint(const glm::vec3& p) const
  {
    return p;
  }
  virtual float MapDistance(float d, const glm::vec3& p) const
  {
    (void)p;
    return d;
  }
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
  /**
   * MapPoint() and MapDistance() over a batch's lanes. The defaults loop the virtual
   * scalar versions; subclasses override them with vectorised loops of their own
   * non-virtual calls (vtkSDFUnaryDefinition.h).
   */
  virtual void MapPoints(const vtkSDFPointBatch& p, vtkSDFPointBatch& q, int n) const;
  virtual void MapDistances(float* d, const vtkSDFPointBatch& p, int n) const;
#endif

  /** GLSL statements defining `vec3 q` from `p`; default q = p. */
  virtual std::string PointGLSL(vtkSDFGLSLWriter* w, int o);
  /** GLSL expression of the child's distance `d` (and `p`); default d. */
  virtual std::string DistanceGLSL(vtkSDFGLSLWriter* w, int o);

  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFUnaryNode(const vtkSDFUnaryNode&) = delete;
  void operator=(const vtkSDFUnaryNode&) = delete;
};

#endif
