#include "vtkSDFPrimitive.h"

#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNodeUtilities.h"

#include <cstring>

//------------------------------------------------------------------------------
vtkSDFPrimitive::vtkSDFPrimitive(const vtkSDFPrimitiveDeclaration& declaration,
  const char* function, const std::vector<int>& argumentSizes)
  : Type(declaration.Type)
  , Description(declaration.Description)
  , Function(function)
{
  const auto& parameters = declaration.Parameters;
  this->Centered = !parameters.empty() && std::strcmp(parameters[0].Name, "center") == 0 &&
    parameters[0].Size == 3;
  for (const vtkSDFParameterDeclaration& p : parameters)
  {
    this->AddParameter(p.Name, p.Size, p.Defaults, p.Constraint);
  }
  // The declaration and the shared function's signature must agree argument by argument.
  const size_t first = this->Centered ? 1 : 0;
  bool match = parameters.size() - first == argumentSizes.size();
  for (size_t i = 0; match && i < argumentSizes.size(); ++i)
  {
    match = parameters[first + i].Size == argumentSizes[i];
  }
  if (!match)
  {
    vtkErrorMacro(<< this->Type << ": the declared parameters do not match the arguments of "
                  << this->Function);
  }
}

vtkSDFPrimitive::~vtkSDFPrimitive() = default;

//------------------------------------------------------------------------------
const char* vtkSDFPrimitive::GetNodeType()
{
  return this->Type.c_str();
}

const char* vtkSDFPrimitive::GetFunctionName()
{
  return this->Function.c_str();
}

const char* vtkSDFPrimitive::GetDescription()
{
  return this->Description.c_str();
}

bool vtkSDFPrimitive::IsCentered()
{
  return this->Centered;
}

//------------------------------------------------------------------------------
bool vtkSDFPrimitive::ComputeBounds(double b[6])
{
  this->Update();
  glm::vec3 lo;
  glm::vec3 hi;
  if (!this->ComputeExtent(lo, hi))
  {
    return false;
  }
  const glm::vec3 c = this->Centered ? this->PackedVec3(0) : glm::vec3(0.0f);
  sdftrace::SetBox(b, c + lo, c + hi);
  return true;
}

//------------------------------------------------------------------------------
void vtkSDFPrimitive::WriteGLSL(
  vtkSDFGLSLWriter* w, int o, const std::vector<std::string>&, std::string& floatBody, std::string&)
{
  floatBody = "  return " + this->WriteCall([&](int i) { return w->Uniform(o + i); }) + ";\n";
}

std::string vtkSDFPrimitive::WriteCall(const std::function<std::string(int)>& value)
{
  auto vec3 = [&](int i)
  { return "vec3(" + value(i) + ", " + value(i + 1) + ", " + value(i + 2) + ")"; };
  std::string call = this->Function + (this->Centered ? "(p - " + vec3(0) : "(p");
  int at = this->Centered ? 3 : 0;
  for (int i = this->Centered ? 1 : 0; i < this->GetNumberOfParameters(); ++i)
  {
    const int size = this->GetParameterSize(i);
    call += ", " + (size == 3 ? vec3(at) : value(at));
    at += size;
  }
  return call + ")";
}

//------------------------------------------------------------------------------
void vtkSDFPrimitive::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Function: " << this->Function << "\n";
}
