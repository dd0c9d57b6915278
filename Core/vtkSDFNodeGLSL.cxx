// vtkSDFNode: the GLSL of a tree (one function per node, children first) and the packed
// values its uniforms take, in the same pre-order. Structure, parameters and packing of a
// node are in vtkSDFNode.cxx, evaluation in vtkSDFNodeEvaluation.cxx.
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNode.h"

#include <string>
#include <vector>

//------------------------------------------------------------------------------
std::string vtkSDFNode::EmitGLSL(vtkSDFGLSLWriter* writer)
{
  this->Update();
  // Offsets are reserved before the children's, in pre-order, matching
  // AppendPackedValues().
  int offset = writer->Reserve(static_cast<int>(this->Packed.size()));
  std::string name = writer->NewFunctionName();
  std::vector<std::string> childNames;
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    childNames.push_back(
      this->IsChildEmitted(i) ? this->Children[i]->EmitGLSL(writer) : std::string());
  }
  std::string floatBody;
  std::string colorBody;
  this->WriteGLSL(writer, offset, childNames, floatBody, colorBody);
  if (colorBody.empty() || this->HasColor)
  {
    int colorOffset = offset + static_cast<int>(this->Packed.size()) - 3;
    colorBody = "  return vec4(" + name + "(p), " + writer->UniformVec3(colorOffset) + ");\n";
  }
  writer->AddFunction("float " + name + "(vec3 p)\n{\n" + floatBody + "}\n");
  writer->AddFunction("vec4 " + name + "c(vec3 p)\n{\n" + colorBody + "}\n");
  return name;
}

void vtkSDFNode::AppendPackedValues(std::vector<float>& out)
{
  this->Update();
  out.insert(out.end(), this->Packed.begin(), this->Packed.end());
  for (size_t i = 0; i < this->Children.size(); ++i)
  {
    if (this->IsChildEmitted(i))
    {
      this->Children[i]->AppendPackedValues(out);
    }
  }
}

void vtkSDFNode::AppendGLSLData(std::vector<float>& texels)
{
  (void)texels;
}
