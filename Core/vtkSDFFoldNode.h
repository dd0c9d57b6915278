/**
 * @class   vtkSDFFoldNode
 * @brief   Base of the operators that fold their children pairwise with one shared
 *          operator: union, intersection, difference, their smooth versions, blend.
 *
 * value = op(...op(op(c0, c1), c2)..., cn), where op and its colour variant are the
 * shared functions <OperatorName> and <OperatorName>C of Shaders/sdf/sdfOperators.glsl,
 * called with the node's first packed value as a third argument when the operator has
 * a parameter (a blend radius or factor). The gradient of each op is a convex
 * combination of (or equal to) the children's, so the Lipschitz constant is the largest
 * of theirs. Intersections also take the max with the distance to their box, which keeps
 * the zero set and keeps the value a bound of the distance to the box outside it.
 */
#ifndef vtkSDFFoldNode_h
#define vtkSDFFoldNode_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

/**
 * Evaluate() for a subclass, its own Combine() called by name so that it inlines: one
 * virtual call per child instead of two. The same arithmetic as vtkSDFFoldNode::Evaluate.
 */
#define vtkSDFFoldEvaluateMacro(thisClass)                                                        \
  float Evaluate(const glm::vec3& p) const override                                              \
  {                                                                                              \
    return this->FoldEvaluate(                                                                   \
      p, [this](float a, float b) { return this->thisClass::Combine(a, b); });                   \
  }

class SDFTRACECORE_EXPORT vtkSDFFoldNode : public vtkSDFNode
{
public:
  vtkTypeMacro(vtkSDFFoldNode, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  double GetLipschitz() override;
  bool ComputeBounds(double bounds[6]) override;
  int GetMinimumNumberOfChildren() override { return 1; }
  int GetMaximumNumberOfChildren() override { return -1; }

#ifndef __VTK_WRAP__
  float Evaluate(const glm::vec3& p) const override;
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const override;
#endif

protected:
  vtkSDFFoldNode();
  ~vtkSDFFoldNode() override;

  /** How the node's box follows from its children's. */
  enum BoundsRules
  {
    UNION_BOUNDS,        ///< the box of all children (unbounded if any child is)
    INTERSECTION_BOUNDS, ///< the common part of the bounded children
    FIRST_CHILD_BOUNDS   ///< the first child's box (differences)
  };
  virtual int GetBoundsRule() const = 0;

  /** The shared GLSL function name, e.g. "sdfSmoothUnion". */
  virtual const char* GetOperatorName() const = 0;

  /** True when the operator takes the node's first packed value as third argument. */
  virtual bool HasOperatorParameter() const
  {
    return false;
  }

  /** How far the surface may grow beyond the union of the children's boxes. */
  virtual double GetBoundsPadding()
  {
    return 0.0;
  }

#ifndef __VTK_WRAP__
  /** The operator in C++: the same shared function as GetOperatorName() names. */
  virtual float Combine(float a, float b) const = 0;
  virtual glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const = 0;
  /**
   * a[i] = Combine(a[i], b[i]) over a batch. The default loops the virtual Combine();
   * subclasses override it with a loop of their own non-virtual call.
   */
  virtual void CombineBatch(float* a, const float* b, int n) const;
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
  /** Evaluate() with the operator given: children folded left to right, then the region. */
  template <typename Combiner>
  float FoldEvaluate(const glm::vec3& p, Combiner combine) const
  {
    float d = this->Children[0]->Evaluate(p);
    for (size_t i = 1; i < this->Children.size(); ++i)
    {
      d = combine(d, this->Children[i]->Evaluate(p));
    }
    return this->RegionAt >= 0 ? this->ClampToRegion(d, p) : d;
  }
  /** The distance clamped to the node's region (RegionAt >= 0). */
  float ClampToRegion(float d, const glm::vec3& p) const;
  /** The operator's parameter (first packed value). */
  float OperatorParameter() const
  {
    return this->PackedFloat(0);
  }
#endif

  void ComputeDerivedValues(std::vector<float>& packed) override;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFFoldNode(const vtkSDFFoldNode&) = delete;
  void operator=(const vtkSDFFoldNode&) = delete;

  bool ComputeChildBounds(double b[6]);

  int RegionAt = -1; // packed index of the clamping region, -1 when none
};

#endif
