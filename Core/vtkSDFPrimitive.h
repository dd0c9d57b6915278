/**
 * @class   vtkSDFPrimitive
 * @brief   Base of the primitives: nodes whose value is one shared GLSL function of the
 *          point and the node's parameters.
 *
 * A primitive is declared once, in its .cxx file, by vtkSDFPrimitiveDefinitionMacro: its
 * JSON type, a one-line description, the shared function of
 * Shaders/sdf/sdfPrimitives.glsl it calls, and its parameters in that function's call
 * order. The GLSL call, the C++ scalar and batch evaluation (the same function compiled
 * as C++ with GLM), the JSON keys and the ParaView source proxy all follow from that
 * declaration. A first parameter named `center` is not passed on: the function is called
 * with p - center. The class itself adds only its typed accessors and its box.
 *
 * Input: a point. Output: the shared function's value (a distance, Lipschitz 1).
 * Example: Core/vtkSDFHexPrism.cxx (a whole primitive), Examples/Cxx/DefaultScene.cxx.
 */
#ifndef vtkSDFPrimitive_h
#define vtkSDFPrimitive_h

#include "SDFTraceCoreModule.h" // export macro
#include "vtkSDFNode.h"

#include <functional> // std::function
#include <string>     // std::string
#include <vector>     // std::vector

#ifndef __VTK_WRAP__
/** One parameter of a primitive, in the shared function's call order. */
struct vtkSDFParameterDeclaration
{
  const char* Name;
  int Size; ///< 1 (float) or 3 (vec3)
  double Defaults[3];
  int Constraint; ///< a vtkSDFNode::ParameterConstraint
};

/** What a primitive is: its JSON type, its description and its parameters. */
struct vtkSDFPrimitiveDeclaration
{
  const char* Type;
  const char* Description;
  std::vector<vtkSDFParameterDeclaration> Parameters;
};

#endif

/**
 * Declares the evaluation of a primitive subclass; vtkSDFPrimitiveDefinitionMacro
 * (vtkSDFPrimitiveDefinition.h) defines it. The wrappers see nothing (glm types).
 */
#ifdef __VTK_WRAP__
#define vtkSDFPrimitiveEvaluateMacro()
#else
#define vtkSDFPrimitiveEvaluateMacro()                                                             \
  float Evaluate(const glm::vec3& p) const override;                                               \
  void EvaluateLanes(const vtkSDFPointBatch& p, float* d, int n) const override
#endif

/**
 * Everything of a primitive class but its typed accessors (vtkSDFFloatParameterMacro,
 * vtkSDFVec3ParameterMacro): New(), the type macro, the evaluation, ComputeExtent() and
 * the constructor, which vtkSDFPrimitiveDefinitionMacro defines from the declaration.
 */
#define vtkSDFPrimitiveMacro(thisClass)                                                            \
  vtkSDFNodeClassMacro(thisClass, vtkSDFPrimitive);                                                \
                                                                                                   \
public:                                                                                            \
  vtkSDFPrimitiveEvaluateMacro();                                                                  \
                                                                                                   \
protected:                                                                                         \
  bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const override

class SDFTRACECORE_EXPORT vtkSDFPrimitive : public vtkSDFNode
{
public:
  vtkTypeMacro(vtkSDFPrimitive, vtkSDFNode);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetNodeType() override;
  bool ComputeBounds(double bounds[6]) override;

  /** The shared GLSL function this primitive calls, e.g. "sdfTorus". */
  const char* GetFunctionName();
  /** One-line description of the primitive (documentation, ParaView). */
  const char* GetDescription();
  /** True when the first parameter is the `center` subtracted from the point. */
  bool IsCentered();

#ifndef __VTK_WRAP__
  /**
   * The GLSL call of the shared function at p, packed value i written as value(i): what
   * WriteGLSL() returns with the uniforms, and a union's data-driven run with its texels.
   */
  std::string WriteCall(const std::function<std::string(int)>& value);
#endif

protected:
#ifndef __VTK_WRAP__
  /**
   * Declares the parameters; `argumentSizes` are the sizes of the shared function's
   * arguments after the point, which must match the declared parameters (the centre
   * excluded). A mismatch is a programming error, reported at construction.
   */
  vtkSDFPrimitive(const vtkSDFPrimitiveDeclaration& declaration, const char* function,
    const std::vector<int>& argumentSizes);
#endif
  ~vtkSDFPrimitive() override;

  /**
   * The box of the surface relative to the centre (or absolute when there is none);
   * false when the primitive is unbounded. Packed values are up to date.
   */
  virtual bool ComputeExtent(glm::vec3& lo, glm::vec3& hi) const = 0;

  void WriteGLSL(vtkSDFGLSLWriter* w, int o, const std::vector<std::string>& children,
    std::string& floatBody, std::string& colorBody) override;

#ifndef __VTK_WRAP__
  /** The shared function `Function` called at p with the packed parameters. */
  template <typename Shared, typename Shared::Pointer Function>
  float Call(const glm::vec3& p) const
  {
    const float* v = this->Packed.data();
    return this->Centered ? Shared::template Call<Function>(p - glm::vec3(v[0], v[1], v[2]), v + 3)
                          : Shared::template Call<Function>(p, v);
  }

  /**
   * d[i] = Call(p.Get(i)) over a batch, the centre test hoisted out of the vectorised loop
   * (defined in vtkSDFPrimitiveDefinition.h).
   */
  template <typename Shared, typename Shared::Pointer Function>
  void CallLanes(const vtkSDFPointBatch& p, float* d, int n) const;
#endif

private:
  vtkSDFPrimitive(const vtkSDFPrimitive&) = delete;
  void operator=(const vtkSDFPrimitive&) = delete;

  std::string Type;
  std::string Description;
  std::string Function;
  bool Centered = false;
};

#endif
