/**
 * @class   vtkSDFNode
 * @brief   Base class of every node of an SDF scene tree.
 *
 * A node is a vtkImplicitFunction whose value is a signed distance or a lower bound of
 * one: negative inside, zero on the surface, positive outside, and never larger in
 * magnitude than the distance to the surface. Bounds are local: a node whose own map or
 * field is not an isometry (twist, bend, affine map, blobs, wrapped implicit function)
 * divides its own value by its own Lipschitz constant over its region
 * (GetLocalLipschitz()), so every value is 1-Lipschitz (GetLipschitz() is 1; a grid's
 * values are its data, with the constant measured from them) and an exact object beside
 * a twist keeps its exact distance. Each node also knows its bounding box, outside which
 * its value is at least the distance to the box (so a union skips the children whose
 * box is farther than its best value so far), emits its GLSL through vtkSDFGLSLWriter
 * and serializes to JSON through vtkSDFSceneIO. vtkImplicitFunction users
 * (vtkSampleFunction, vtkCutter, ...) therefore see a field whose zero set is the surface
 * and which is an exact distance where the tree is exact and a bound elsewhere.
 *
 * Parameters are declared by subclasses with AddParameter(); each has one to three
 * components, each a number or a time expression in `t` (vtkFunctionParser syntax,
 * e.g. "0.1*sin(4*t)"). Their current values are packed into a float block that the
 * CPU evaluation and the GPU uniform array share: changing a value re-uploads it,
 * changing the tree (GetStructureKey()) recompiles the shader.
 *
 * Input: a point in the node's frame. Output: EvaluateFunction() (distance or bound),
 * EvaluateGradient() (central differences of the same function).
 * Example: Examples/Cxx/DefaultScene.cxx
 */
#ifndef vtkSDFNode_h
#define vtkSDFNode_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkImplicitFunction.h"
#include "vtkSmartPointer.h" // vtkSmartPointer

#include <mutex> // std::recursive_mutex

#include <memory> // std::unique_ptr
#include <string> // std::string
#include <vector> // std::vector

#ifndef __VTK_WRAP__
#include <glm/vec3.hpp> // glm::vec3
#include <glm/vec4.hpp> // glm::vec4

#include "vtkSDFPointBatch.h" // vtkSDFPointBatch
#endif

/**
 * Typed accessors of a parameter declared by name (see SetParameter/GetParameter):
 * SetName(v) and GetName() for a float parameter `key`, SetName(x, y, z) and
 * GetName(v[3]) for a vec3 one. They are plain public methods, wrapped like any other.
 */
#define vtkSDFFloatParameterMacro(name, key)                                                       \
  void Set##name(double v)                                                                         \
  {                                                                                                \
    this->SetParameter(key, v);                                                                    \
  }                                                                                                \
  double Get##name()                                                                               \
  {                                                                                                \
    return this->GetParameter(key);                                                                \
  }

#define vtkSDFVec3ParameterMacro(name, key)                                                        \
  void Set##name(double x, double y, double z)                                                     \
  {                                                                                                \
    this->SetParameter(key, x, y, z);                                                              \
  }                                                                                                \
  void Get##name(double v[3])                                                                      \
  {                                                                                                \
    this->GetParameterVector(key, v);                                                              \
  }

/**
 * The skeleton of a concrete node class: public New() and type macro, a protected
 * default constructor (defined in the .cxx) and destructor, deleted copies. It leaves
 * the access at private: the class goes on with its own `public:` section.
 */
#define vtkSDFNodeClassMacro(thisClass, superClass)                                                \
public:                                                                                            \
  static thisClass* New();                                                                         \
  vtkTypeMacro(thisClass, superClass);                                                             \
                                                                                                   \
protected:                                                                                         \
  thisClass();                                                                                     \
  ~thisClass() override = default;                                                                 \
                                                                                                   \
private:                                                                                           \
  thisClass(const thisClass&) = delete;                                                            \
  void operator=(const thisClass&) = delete

class vtkCallbackCommand;
class vtkSDFGLSLWriter;

class SDFTRACECORE_EXPORT vtkSDFNode : public vtkImplicitFunction
{
public:
  vtkTypeMacro(vtkSDFNode, vtkImplicitFunction);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Constraint a parameter's components must satisfy. */
  enum ParameterConstraint
  {
    ANY = 0,
    POSITIVE = 1,
    NON_NEGATIVE = 2,
    UNIT_INTERVAL = 3,
    NEGATIVE = 4,
    DIRECTION = 5 ///< a vector of finite components, packed normalized (must not be zero)
  };

  /** The JSON "type" of this node, e.g. "sphere". */
  virtual const char* GetNodeType() = 0;

  ///@{
  /** Distance (or bound) at x, and its gradient by central differences. */
  using vtkImplicitFunction::EvaluateFunction;
  double EvaluateFunction(double x[3]) override;
  void EvaluateGradient(double x[3], double g[3]) override;
  ///@}

  /**
   * Lipschitz constant of EvaluateFunction() at the current time, the largest of the
   * subtree's: 1 for every node but a grid (its measured constant), since the nodes that
   * are not isometries divide their own value by GetLocalLipschitz(). Sphere tracing,
   * picking and the filters' skip rules divide by it and so stay valid for any node.
   */
  virtual double GetLipschitz();

  /**
   * The constant this node divides its own value by to keep it 1-Lipschitz: the slope
   * of its own domain map or field over its region (a twist's or bend's shear, an affine
   * map's largest singular value, blobs' field, a wrapped implicit function's given
   * constant). 1 for exact primitives, operators, rigid and uniformly scaled transforms,
   * round, onion, non-uniform scale (its min-factor correction needs no division) and
   * grids. Where it is above 1 the value is a bound, not the exact distance.
   */
  virtual double GetLocalLipschitz() { return 1.0; }

  /**
   * Axis-aligned box that contains the surface (the zero set) at the current time, and
   * outside which the value is at least the distance to the box: nodes whose value is a
   * bound take the max with that distance, so a union may skip a child whose box is
   * farther than its best value so far without changing its value.
   * Returns false when the node is unbounded (e.g. a plane).
   */
  virtual bool ComputeBounds(double bounds[6]) = 0;

  /**
   * A rough cost of one evaluation of the subtree, in evaluations of a simple primitive
   * (about the cost of a distance to a box). Operators test the box of a child that costs
   * at least GetCullingCost() before evaluating it; cheaper children are evaluated
   * outright. Valid after Update().
   */
  int GetEvaluationCost() const { return this->EvaluationCost; }

  /** The cost from which an operator tests a child's box first. */
  static int GetCullingCost() { return 3; }

  /**
   * The box of the bounded part of the surface: ComputeBounds() with unions, smooth
   * unions and blends leaving out their unbounded children (a ground plane beside
   * objects gives the objects' box). False when no part is bounded (a plane alone).
   * What a camera reset frames; the renderer traces the unbounded rest to the far plane.
   */
  bool ComputeFiniteBounds(double bounds[6]);

  ///@{
  /** Children (operators and transforms have them; primitives do not). */
  int GetNumberOfChildren();
  vtkSDFNode* GetChild(int i);
  void AddChild(vtkSDFNode* child);
  void SetChild(int i, vtkSDFNode* child);
  void RemoveAllChildren();
  /** Minimum and maximum number of children this node accepts (-1: unlimited). */
  virtual int GetMinimumNumberOfChildren() { return 0; }
  virtual int GetMaximumNumberOfChildren() { return 0; }
  ///@}

  ///@{
  /** Parameters by name. Setters return false (and report an error) on bad values. */
  int GetNumberOfParameters();
  const char* GetParameterName(int i);
  int GetParameterSize(int i);
  int FindParameter(const char* name);
  bool SetParameter(const char* name, double v);
  bool SetParameter(const char* name, double v0, double v1, double v2);
  bool SetParameterComponent(const char* name, int component, double v);
  bool SetParameterExpression(const char* name, int component, const char* expression);
  /** The expression of a component, or an empty string when it is a plain number. */
  const char* GetParameterExpression(const char* name, int component);
  /** Current (time-evaluated) value of a component. */
  double GetParameter(const char* name, int component = 0);
  /** Current values of a three-component parameter. */
  void GetParameterVector(const char* name, double v[3]);
  /** The ParameterConstraint of parameter i. */
  int GetParameterConstraint(int i);
  /** Whether v satisfies the constraint, and the constraint in words. */
  static bool IsValidValue(int constraint, double v);
  static const char* GetConstraintDescription(int constraint);
  ///@}

  ///@{
  /** Per-node colour used in per-node colouring mode; unset nodes inherit. */
  void SetColor(double r, double g, double b);
  double* GetColor() VTK_SIZEHINT(3) { return this->Color; }
  vtkGetMacro(HasColor, bool);
  void UnsetColor();
  ///@}

  ///@{
  /** Time of the parameter expressions; SetTime propagates to the subtree. */
  void SetTime(double t);
  vtkGetMacro(Time, double);
  ///@}

  /** True when any parameter in the subtree depends on time. */
  bool IsTimeDependent();

  /**
   * Describes the tree's structure (types, child counts, parameter sizes) but no
   * values: the shader is rebuilt when and only when this changes.
   */
  std::string GetStructureKey();

  /** MTime of the subtree, external data (a grid's image, a wrapped function) included. */
  vtkMTimeType GetMTime() override;

  /**
   * Recomputes packed values in the subtree (children first) when anything changed.
   * Evaluate() and GLSL emission use the packed values; call this after edits. A child's
   * Modified() marks its parents modified too, so an unchanged tree is recognised in O(1)
   * at its root (EvaluateFunction() and so vtkImplicitFunction::FunctionValue() call this
   * per point); subtrees with external data compare the data's MTime as well. Safe to call
   * from several threads.
   */
  void Update();

  /** True when `node` is this node or lies in its subtree. */
  bool Contains(vtkSDFNode* node);

  /** Checks that the subtree is complete (child counts); fills msg on failure. */
  bool Validate(std::string& msg);

#ifndef __VTK_WRAP__
  /** Distance (bound) at p; thread-safe after Update(). */
  virtual float Evaluate(const glm::vec3& p) const = 0;

  /** The most points one EvaluateLanes() or EvaluateBatch() call takes. */
  static constexpr int MaximumBatchSize = vtkSDFPointBatch::Capacity;

  /**
   * d[i] = Evaluate(p.Get(i)) for 0 <= i < n <= MaximumBatchSize; thread-safe after
   * Update(). The points are in structure-of-arrays layout, and each node's override is
   * a loop over the lanes that the compiler vectorises (8 lanes per instruction with
   * AVX2, chosen at run time, else 4 with SSE2; vtkSDFLanes.h), with one virtual call per
   * node per batch. Fold nodes keep their box culling: the lanes a far child may change
   * are gathered into a smaller batch for it, and a child no lane needs is skipped.
   * The values are those of Evaluate(), bit for bit, for every node kind (TestSDFLanes):
   * the loops compute each lane with the scalar code's operations in its order, without
   * FMA contraction. Twist and bend take the sine and cosine of their angles from a
   * polynomial that vectorises, in Evaluate() as here (absolute error at most 2e-7
   * against the exact values; std::sin and std::cos where the region allows an angle
   * beyond 8192 radians). Grids, wrapped VTK implicit functions and a union's data-driven
   * run evaluate their lanes one by one.
   * The default loops Evaluate().
   */
  virtual void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const;

  /** EvaluateLanes() of n <= MaximumBatchSize points stored one after the other. */
  void EvaluateBatch(const glm::vec3* p, float* d, int n) const;

  /** EvaluateLanes() over any number of points stored one after the other, in batches. */
  void EvaluateMany(const glm::vec3* p, float* d, size_t n) const;
  /**
   * (distance, r, g, b) for per-node colouring: a node with its own colour paints its
   * whole subtree, otherwise the children's colours follow the CSG.
   */
  glm::vec4 EvaluateColor(const glm::vec3& p) const;

  /**
   * Emits this node's GLSL functions `float <name>(vec3 p)` and
   * `vec4 <name>c(vec3 p)` through the writer and returns <name>.
   */
  std::string EmitGLSL(vtkSDFGLSLWriter* writer);

  /** Appends the packed values of the subtree in emission (pre-order) order. */
  void AppendPackedValues(std::vector<float>& out);

  /**
   * For each value AppendPackedValues() appends, 1 where it may change with time and 0
   * where only an edit changes it: a parameter component without an expression, or a
   * value derived in a subtree that does not depend on time, or a colour.
   */
  void AppendPackedTimeDependence(std::vector<char>& out);

  /**
   * Appends the node's GPU data (RGBA float texels, vtkSDFGLSLWriter::AddData): nothing
   * by default; a union with a data-driven run appends its BVH and primitives.
   */
  virtual void AppendGLSLData(std::vector<float>& texels);

  /** Packed values of this node (without children). */
  const std::vector<float>& GetPackedValues() const
  {
    return this->Packed;
  }

  /** Colour (r, g, b) as floats, for EvaluateColor. */
  glm::vec3 GetColorVector() const;
#endif

protected:
  vtkSDFNode();
  ~vtkSDFNode() override;

  /** Declares a parameter; returns its index. Call from the constructor only. */
  int AddParameter(const char* name, int size, const double* defaults, int constraint);
  int AddParameter(const char* name, double value, int constraint);
  int AddParameter(const char* name, double v0, double v1, double v2, int constraint);

  /** Current value of parameter i, component c (as packed, before derivation). */
  double Value(int i, int c = 0) const;

  /** Whether any component of parameter i is an expression (of time). */
  bool IsParameterTimeDependent(int i) const;

  /** The cost of this node's own work per evaluation (GetEvaluationCost() adds the children's). */
  virtual int GetOwnEvaluationCost()
  {
    return 1;
  }

  /** True inside ComputeFiniteBounds() (on this thread): unions skip unbounded children. */
  static bool IsComputingFiniteBounds();

  /**
   * False for a child whose values and GLSL live in this node's GPU data (a union's
   * data-driven run): EmitGLSL(), AppendPackedValues() and AppendPackedTimeDependence()
   * then skip its subtree, and GetStructureKey() marks it.
   */
  virtual bool IsChildEmitted(size_t i) const
  {
    (void)i;
    return true;
  }

  /**
   * True for nodes whose values follow data outside the tree (an image, a VTK implicit
   * function) that can change without the node being told; Update() then compares
   * GetMTime() with the packed values' time instead of trusting the node's own MTime.
   */
  virtual bool HasExternalData() const
  {
    return false;
  }

  /**
   * Appends values derived from the parameters and the children's state (matrices,
   * Lipschitz constants, regions) after the parameters' own components; the colour
   * is packed last, at GetPackedValues().size() - 3.
   */
  virtual void ComputeDerivedValues(std::vector<float>& packed)
  {
    (void)packed;
  }

#ifndef __VTK_WRAP__
  /** Colour evaluation of nodes without their own colour; default: the node's colour. */
  virtual glm::vec4 EvaluateChildrenColor(const glm::vec3& p) const;
#endif

  /**
   * Writes the bodies of this node's two functions. `p` is the input point, children
   * are called through childNames[i] (float) and childNames[i] + "c" (vec4), and the
   * writer's Uniform(offset + i) names packed value i. floatBody must return a float,
   * colorBody a vec4.
   */
  virtual void WriteGLSL(vtkSDFGLSLWriter* writer, int offset,
    const std::vector<std::string>& childNames, std::string& floatBody, std::string& colorBody) = 0;

#ifndef __VTK_WRAP__
  /** Convenience: packed values i..i+2 as a vector. */
  glm::vec3 PackedVec3(int i) const
  {
    const float* v = this->Packed.data() + i;
    return glm::vec3(v[0], v[1], v[2]);
  }
  float PackedFloat(int i) const
  {
    return this->Packed[static_cast<size_t>(i)];
  }
#endif

  std::vector<vtkSDFNode*> Children;
  std::vector<float> Packed;
  double Time = 0.0;
  double Color[3] = { 0.8, 0.8, 0.8 };
  bool HasColor = false;

private:
  vtkSDFNode(const vtkSDFNode&) = delete;
  void operator=(const vtkSDFNode&) = delete;

  bool CheckValue(int i, double v);
  void EvaluateExpressions();
  bool AcceptChild(vtkSDFNode* child);
  void WatchChild(vtkSDFNode* child, size_t i);
  void ForgetChild(size_t i);
  bool IsUpToDate();
  struct Parameter;
  void PackParameter(const Parameter& p, std::vector<float>& packed);
  static void ChildModified(vtkObject*, unsigned long, void* clientData, void*);

  std::vector<std::unique_ptr<Parameter>> Parameters;
  vtkTimeStamp PackedTime;
  // Observers that forward a child's ModifiedEvent to this node, one per child slot.
  vtkSmartPointer<vtkCallbackCommand> ChildObserver;
  std::vector<unsigned long> ChildTags;
  // Whether the subtree held a node with external data at the last Update().
  bool ExternalInSubtree = false;
  int EvaluationCost = 1;
  std::recursive_mutex UpdateMutex;
};

#endif
