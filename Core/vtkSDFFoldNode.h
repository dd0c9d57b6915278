/**
 * @class   vtkSDFFoldNode
 * @brief   Base of the operator families that fold their children pairwise with one
 *          shared operator: vtkSDFBoolean (union, intersection, difference),
 *          vtkSDFSmoothBoolean (their smooth versions) and vtkSDFBlend.
 *
 * A family is one class whose Operation selects a row of its operator table
 * (vtkSDFFoldNode::Operator: JSON type, shared function, bounds rule, child counts), the
 * way vtkImplicitBoolean is one class with an operation enum; vtkSDFFoldDefinition.h
 * defines its evaluation from the shared functions.
 *
 * value = op(...op(op(c0, c1), c2)..., cn), where op and its colour variant are the
 * shared functions <OperatorName> and <OperatorName>C of Shaders/sdf/sdfOperators.glsl,
 * called with the node's first packed value as a third argument when the operator has
 * a parameter (a blend radius or factor). The gradient of each op is a convex
 * combination of (or equal to) the children's, so 1-Lipschitz children give a
 * 1-Lipschitz value. Intersections also take the max with the distance to their box,
 * which keeps the zero set and keeps the value at least the distance to the box outside it.
 *
 * Culling: outside its box a child's value is at least the distance to the box
 * (vtkSDFNode::ComputeBounds), so where that distance is at least the value t below which
 * the child could change the result, the child is not evaluated and the result is the
 * same. t is d (+ k) for unions and smooth unions (d the value so far, k the radius: the
 * smooth minimum of a and b is a when b >= a + k) and -d (+ k) for the subtracted child
 * of differences; intersections and blends evaluate every child. Only children that cost
 * more than a box test (vtkSDFNode::GetCullingCost()) are tested, and a union, whose min
 * does not depend on the order, evaluates its cheap children first so that their values
 * cull the costly ones. The emitted GLSL culls the same way when the writer's
 * CullChildren is on. The colour functions, evaluated once per hit, do not cull.
 *
 * Data-driven runs: in a union (the operator whose culling is UNORDERED_CULLING), when
 * at least DataDrivenThreshold children (default 16) are primitives of one kind with a
 * centre and a box (spheres, boxes, tori, ...; not planes), the largest such group is a
 * run: a bounding volume hierarchy over the run's boxes (sdftrace::ChildBVH) replaces
 * one call per child, in C++ and in GLSL. The GLSL reads the run's packed values from a
 * data texture (vtkSDFGLSLWriter::AddData) in a bounded loop instead of calling one
 * emitted function per child, so the source and the uniform array no longer grow with
 * the run, and a point visits only the children whose box may hold a value below the
 * best so far: the value is the plain min bit for bit. Colours too come from the data,
 * the nearest child's colour. Other children fold as before.
 */
#ifndef vtkSDFFoldNode_h
#define vtkSDFFoldNode_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

#include <memory> // std::unique_ptr

#ifndef __VTK_WRAP__
namespace sdftrace
{
class ChildBVH;
}
#endif

/**
 * The skeleton of an operator family class (vtkSDFNodeClassMacro, PrintSelf, Evaluate and
 * the operator in C++: GetOperators, CombineColor, CombineBatch, CombineScattered). It
 * leaves the access at protected.
 */
#ifdef __VTK_WRAP__
#define vtkSDFFoldNodeMacro(thisClass)                                                             \
  vtkSDFNodeClassMacro(thisClass, vtkSDFFoldNode);                                                 \
                                                                                                   \
public:                                                                                            \
  void PrintSelf(ostream& os, vtkIndent indent) override;                                          \
                                                                                                   \
protected:
#else
#define vtkSDFFoldNodeMacro(thisClass)                                                             \
  vtkSDFNodeClassMacro(thisClass, vtkSDFFoldNode);                                                 \
                                                                                                   \
public:                                                                                            \
  void PrintSelf(ostream& os, vtkIndent indent) override;                                          \
  float Evaluate(const glm::vec3& p) const override;                                               \
                                                                                                   \
protected:                                                                                         \
  const Operator* GetOperators(int& count) const override;                                         \
  glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const override;                   \
  void CombineBatch(float* a, const float* b, int n) const override;                               \
  void CombineScattered(float* a, const float* b, const unsigned char* index, int m) const override
#endif

class SDFTRACECORE_EXPORT vtkSDFFoldNode : public vtkSDFNode
{
public:
  vtkTypeMacro(vtkSDFFoldNode, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  bool ComputeBounds(double bounds[6]) override;
  const char* GetNodeType() override;
  int GetMinimumNumberOfChildren() override;
  int GetMaximumNumberOfChildren() override;

  ///@{
  /** The operator, an index into the family's table (see the subclass's enum). */
  void SetOperation(int operation);
  vtkGetMacro(Operation, int);
  /** The number of operators of the family. */
  int GetNumberOfOperations();
  /** The shared GLSL function of the operator, e.g. "sdfSmoothUnion". */
  const char* GetOperatorName();
  ///@}

  ///@{
  /**
   * The fewest primitives of one kind that a union evaluates and emits as a data-driven
   * run (see the class comment); 0 turns runs off. Default 16.
   */
  vtkSetClampMacro(DataDrivenThreshold, int, 0, VTK_INT_MAX);
  vtkGetMacro(DataDrivenThreshold, int);
  ///@}

  /** The number of children in the data-driven run after Update() (0: none). */
  int GetNumberOfDataDrivenChildren();

  void AppendGLSLData(std::vector<float>& texels) override;

#ifndef __VTK_WRAP__
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override;

  /** How the node's box follows from its children's. */
  enum BoundsRules{
    UNION_BOUNDS,        ///< the box of all children (unbounded if any child is)
    INTERSECTION_BOUNDS, ///< the common part of the bounded children
    FIRST_CHILD_BOUNDS   ///< the first child's box (differences)
  };

  /** Which children may be skipped where their box is far (see the class comment). */
  enum CullingRules{
    NO_CULLING,
    MIN_CULLING,       ///< children after the first, where their box is beyond d (+ k)
    UNORDERED_CULLING, ///< MIN_CULLING, the cheap children evaluated first (min only)
    SUBTRAHEND_CULLING ///< the second child, where its box is beyond -d (+ k)
  };

  /** One row of a family's operator table. */
  struct Operator
  {
    const char* Type;     ///< the JSON type
    const char* Function; ///< the shared GLSL function (and its colour variant + "C")
    int BoundsRule;
    int MinimumChildren;
    int MaximumChildren; ///< -1: unlimited
    int CullingRule;
  };
#endif

protected:
  vtkSDFFoldNode();
  ~vtkSDFFoldNode() override;

#ifndef __VTK_WRAP__
  /** The family's operator table and its length. */
  virtual const Operator* GetOperators(int& count) const = 0;
  /** GetOperators() of a family whose table is a static array. */
  template <size_t N>
  static const Operator* OperatorTable(const Operator (&table)[N], int& count)
  {
    count = static_cast<int>(N);
    return table;
  }
  const Operator& GetOperator() const;
#endif

  /** True when the operator takes the node's first packed value as third argument. */
  bool HasOperatorParameter()
  {
    return this->GetNumberOfParameters() > 0;
  }

  /** How far the surface may grow beyond the union of the children's boxes. */
  virtual double GetBoundsPadding()
  {
    return 0.0;
  }

#ifndef __VTK_WRAP__
  /** The operator in C++: the same shared function as GetOperatorName() names. */
  virtual glm::vec4 CombineColor(const glm::vec4& a, const glm::vec4& b) const = 0;
  /** a[i] = op(a[i], b[i]) over a batch. */
  virtual void CombineBatch(float* a, const float* b, int n) const = 0;
  glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const override;
  /** a[index[j]] = op(a[index[j]], b[j]) for j < m (a batch's culled subset). */
  virtual void CombineScattered(
    float* a, const float* b, const unsigned char* index, int m) const = 0;
  /**
   * Evaluate() with the operator given: children folded in evaluation order (culled
   * where their box is far), then the region.
   */
  template <typename Combiner>
  float FoldEvaluate(const glm::vec3& p, Combiner combine) const
  {
    if (this->Run)
    {
      return this->EvaluateWithRun(p);
    }
    const int* order = this->Order.data();
    float d = this->Children[static_cast<size_t>(order[0])]->Evaluate(p);
    for (size_t j = 1; j < this->Children.size(); ++j)
    {
      const size_t i = static_cast<size_t>(order[j]);
      if (this->BoxAt[i] < 0 || this->MayChange(p, this->BoxAt[i], d))
      {
        d = combine(d, this->Children[i]->Evaluate(p));
      }
    }
    return this->RegionAt >= 0 ? this->ClampToRegion(d, p) : d;
  }
  /** A union's value with its data-driven run (Run is set). */
  float EvaluateWithRun(const glm::vec3& p) const;
  /** Whether the child whose box is packed at `box` may change the value d so far at p. */
  bool MayChange(const glm::vec3& p, int box, float d) const;
  /**
   * The number of lanes of p where MayChange(p, box, d); when some but not all, copies
   * them into near, lane i of p to lane j of near with index[j] = i.
   */
  int GatherNear(const vtkSDFPointBatch& p, const float* d, int n, int box, vtkSDFPointBatch& near,
    unsigned char* index) const;
  /** The distance clamped to the node's region (RegionAt >= 0). */
  float ClampToRegion(float d, const glm::vec3& p) const;
  /** The operator's parameter (first packed value). */
  float OperatorParameter() const
  {
    return this->PackedFloat(0);
  }
#endif

  void ComputeDerivedValues(std::vector<float>& packed) override;
  bool IsChildEmitted(size_t i) const override;
  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

private:
  vtkSDFFoldNode(const vtkSDFFoldNode&) = delete;
  void operator=(const vtkSDFFoldNode&) = delete;

  bool ComputeChildBounds(double b[6]);
  void ComputeCulling(std::vector<float>& packed);
  std::string CullingReach(vtkSDFGLSLWriter* w, int o);
  void FindRun();
  void WriteRunGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody);
  std::string WriteRunElement();
  std::string WriteFoldStep(vtkSDFGLSLWriter* w, int o, size_t i, const std::string& arguments);
#ifndef __VTK_WRAP__
  vtkSDFNode* RunChild(int e) const;
  int GetRunStride() const;
  glm::vec4 EvaluateRunColor(const glm::vec3& p) const;
#endif

  int RegionAt = -1; // packed index of the clamping region, -1 when none
  // Children in evaluation order, and the packed index of each child's culling box
  // (centre, half sizes), -1 for a child evaluated without a test.
  std::vector<int> Order;
  std::vector<int> BoxAt;
  // The culling threshold is CullingSign * d, plus the operator's parameter when
  // CullingSlack is set.
  float CullingSign = 1.0f;
  bool CullingSlack = false;
  int DataDrivenThreshold = 16;
#ifndef __VTK_WRAP__
  // The data-driven run: its BVH (null when there is none), its children (element i is
  // child RunChildren[i]), whether each child is in it, and the number of children in
  // Order folded before it (those evaluated without a box test).
  std::unique_ptr<sdftrace::ChildBVH> Run;
  std::vector<int> RunChildren;
  std::vector<char> InRun;
  size_t RunAt = 0;
#endif

protected:
  int Operation = 0;
};

#endif
