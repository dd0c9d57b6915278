#include "vtkSDFGLSLWriter.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkSDFChildBVH.h"
#include "vtkSDFNode.h"

#include "sdfDeform.h"
#include "sdfOperators.h"
#include "sdfPrimitives.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

vtkStandardNewMacro(vtkSDFGLSLWriter);

vtkSDFGLSLWriter::vtkSDFGLSLWriter() = default;

vtkSDFGLSLWriter::~vtkSDFGLSLWriter()
{
  this->Reset();
}

void vtkSDFGLSLWriter::Reset()
{
  for (vtkSDFNode* r : this->Roots)
  {
    r->UnRegister(this);
  }
  this->Roots.clear();
  this->Values.clear();
  this->TimeDependence.clear();
  for (vtkImageData* t : this->Textures)
  {
    t->UnRegister(this);
  }
  this->Textures.clear();
  for (vtkSDFNode* d : this->DataOwners)
  {
    d->UnRegister(this);
  }
  this->DataOwners.clear();
  this->Functions.clear();
  this->NumberOfValues = 0;
  this->NumberOfFunctions = 0;
}

bool vtkSDFGLSLWriter::AddScene(vtkSDFNode* root, const char* entry)
{
  if (!root || !entry)
  {
    vtkErrorMacro(<< "AddScene needs a node and an entry name");
    return false;
  }
  std::string msg;
  if (!root->Validate(msg))
  {
    vtkErrorMacro(<< "Invalid SDF tree: " << msg);
    return false;
  }
  root->Register(this);
  this->Roots.push_back(root);
  if (this->InlineConstants)
  {
    // The root's values start at the current NumberOfValues, as its Reserve() calls do.
    this->Values.resize(static_cast<size_t>(this->NumberOfValues), 0.0f);
    this->TimeDependence.resize(static_cast<size_t>(this->NumberOfValues), 1);
    root->AppendPackedValues(this->Values);
    root->AppendPackedTimeDependence(this->TimeDependence);
  }
  std::string name = root->EmitGLSL(this);
  this->AddFunction(std::string("float ") + entry + "(vec3 p) { return " + name + "(p); }\n");
  this->AddFunction(std::string("vec4 ") + entry + "c(vec3 p) { return " + name + "c(p); }\n");
  return true;
}

std::string vtkSDFGLSLWriter::GetLibrarySource()
{
  return std::string(sdfPrimitives) + "\n" + sdfOperators + "\n" + sdfDeform + "\n";
}

std::string vtkSDFGLSLWriter::GetSource()
{
  std::ostringstream s;
  s << "uniform float sdfP[" << this->GetNumberOfUniformValues() << "];\n";
  for (size_t i = 0; i < this->Textures.size(); ++i)
  {
    s << "uniform sampler3D " << GetTextureName(static_cast<int>(i)) << ";\n";
  }
  for (size_t i = 0; i < this->DataOwners.size(); ++i)
  {
    s << "uniform sampler2D " << GetDataName(static_cast<int>(i)) << ";\n";
  }
  s << GetLibrarySource();
  s << this->Functions;
  return s.str();
}

int vtkSDFGLSLWriter::GetNumberOfUniformValues()
{
  return std::max(this->NumberOfValues, 1);
}

void vtkSDFGLSLWriter::CollectUniformValues(std::vector<float>& values)
{
  values.clear();
  for (vtkSDFNode* r : this->Roots)
  {
    r->AppendPackedValues(values);
  }
  values.resize(static_cast<size_t>(this->GetNumberOfUniformValues()), 0.0f);
}

int vtkSDFGLSLWriter::Reserve(int count)
{
  int offset = this->NumberOfValues;
  this->NumberOfValues += count;
  return offset;
}

std::string vtkSDFGLSLWriter::NewFunctionName()
{
  return "sdfN" + std::to_string(this->NumberOfFunctions++);
}

void vtkSDFGLSLWriter::AddFunction(const std::string& code)
{
  this->Functions += code;
}

std::string vtkSDFGLSLWriter::Uniform(int index)
{
  const size_t i = static_cast<size_t>(index);
  if (this->InlineConstants && i < this->Values.size() && !this->TimeDependence[i] &&
    std::isfinite(this->Values[i]))
  {
    // Nine significant digits give the float back exactly, in the C locale whatever the
    // application's; the parentheses keep a minus sign from merging with an operator.
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text << std::setprecision(9) << this->Values[i];
    std::string literal = text.str();
    if (literal.find_first_of(".e") == std::string::npos)
    {
      literal += ".0";
    }
    return "(" + literal + ")";
  }
  return "sdfP[" + std::to_string(index) + "]";
}

std::string vtkSDFGLSLWriter::UniformVec3(int index)
{
  return "vec3(" + this->Uniform(index) + ", " + this->Uniform(index + 1) + ", " +
    this->Uniform(index + 2) + ")";
}

std::string vtkSDFGLSLWriter::UniformMat3(int index)
{
  std::string s = "mat3(";
  for (int i = 0; i < 9; ++i)
  {
    s += this->Uniform(index + i) + (i < 8 ? ", " : ")");
  }
  return s;
}

namespace
{
// The index of o in list, appended (and registered by owner) when it is not there yet.
template <class T>
int FindOrRegister(std::vector<T*>& list, T* o, vtkObjectBase* owner)
{
  auto it = std::find(list.begin(), list.end(), o);
  if (it != list.end())
  {
    return static_cast<int>(it - list.begin());
  }
  o->Register(owner);
  list.push_back(o);
  return static_cast<int>(list.size()) - 1;
}
}

int vtkSDFGLSLWriter::AddTexture(vtkImageData* image)
{
  if (!image)
  {
    vtkErrorMacro(<< "AddTexture needs an image");
    return -1;
  }
  return FindOrRegister(this->Textures, image, this);
}

int vtkSDFGLSLWriter::AddData(vtkSDFNode* owner)
{
  return FindOrRegister(this->DataOwners, owner, this);
}

int vtkSDFGLSLWriter::GetNumberOfData()
{
  return static_cast<int>(this->DataOwners.size());
}

std::string vtkSDFGLSLWriter::GetDataName(int k)
{
  return "sdfData" + std::to_string(k);
}

int vtkSDFGLSLWriter::GetDataWidth()
{
  return sdftrace::ChildBVH::DataWidth;
}

void vtkSDFGLSLWriter::CollectData(int k, std::vector<float>& texels)
{
  texels.clear();
  if (k >= 0 && k < this->GetNumberOfData())
  {
    vtkSDFNode* owner = this->DataOwners[static_cast<size_t>(k)];
    owner->Update();
    owner->AppendGLSLData(texels);
  }
}

int vtkSDFGLSLWriter::GetNumberOfTextures()
{
  return static_cast<int>(this->Textures.size());
}

vtkImageData* vtkSDFGLSLWriter::GetTexture(int i)
{
  return (i >= 0 && i < this->GetNumberOfTextures()) ? this->Textures[static_cast<size_t>(i)]
                                                     : nullptr;
}

std::string vtkSDFGLSLWriter::GetTextureName(int i)
{
  return "sdfTex" + std::to_string(i);
}

void vtkSDFGLSLWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Trees: " << this->Roots.size() << "\n";
  os << indent << "UniformValues: " << this->NumberOfValues << "\n";
  os << indent << "Functions: " << this->NumberOfFunctions << "\n";
  os << indent << "Textures: " << this->Textures.size() << "\n";
  os << indent << "Data: " << this->DataOwners.size() << "\n";
  os << indent << "InlineConstants: " << this->InlineConstants << "\n";
  os << indent << "CullChildren: " << this->CullChildren << "\n";
}
