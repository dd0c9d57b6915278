#include "vtkSDFSceneShader.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkSDFNode.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <sstream>

vtkStandardNewMacro(vtkSDFSceneShader);

//------------------------------------------------------------------------------
vtkSDFSceneShader::vtkSDFSceneShader()
{
  this->Writer = vtkSDFGLSLWriter::New();
}

//------------------------------------------------------------------------------
vtkSDFSceneShader::~vtkSDFSceneShader()
{
  this->FreeTextures(nullptr, 0);
  this->FreeData(nullptr);
  this->Writer->Delete();
}

//------------------------------------------------------------------------------
std::string vtkSDFSceneShader::ComputeKey(vtkSDFNode* sdf, vtkSDFNode* colorSDF)
{
  std::string key =
    sdf->GetStructureKey() + "|" + (colorSDF ? colorSDF->GetStructureKey() : std::string());
  if (!this->InlineConstants)
  {
    return key;
  }
  // The literals are the values that do not depend on time: their bits join the key
  // (checked every frame, so without emitting the source).
  key += "|inline|";
  for (vtkSDFNode* tree : { sdf, colorSDF })
  {
    if (!tree)
    {
      continue;
    }
    std::vector<float> values;
    std::vector<char> timeDependent;
    tree->AppendPackedValues(values);
    tree->AppendPackedTimeDependence(timeDependent);
    for (size_t i = 0; i < values.size(); ++i)
    {
      if (!timeDependent[i])
      {
        key.append(reinterpret_cast<const char*>(&values[i]), sizeof(float));
      }
    }
  }
  return key;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneShader::Update(vtkSDFNode* sdf, vtkSDFNode* colorSDF)
{
  if (!sdf)
  {
    this->LastError = "No SDF to emit as GLSL";
    return false;
  }
  // Grid and implicit-function nodes refresh their texture images here.
  sdf->Update();
  if (colorSDF)
  {
    colorSDF->Update();
  }
  std::string key = this->ComputeKey(sdf, colorSDF);
  if (sdf == this->Trees[0] && colorSDF == this->Trees[1] && key == this->Key)
  {
    return true;
  }
  this->Writer->Reset();
  this->Writer->SetInlineConstants(this->InlineConstants);
  this->Trees[0] = this->Trees[1] = nullptr;
  this->Key.clear();
  if (!this->Writer->AddScene(sdf, "sdfMap") ||
    (colorSDF && !this->Writer->AddScene(colorSDF, "sdfColorField")))
  {
    this->Writer->Reset();
    this->LastError = "The SDF cannot be emitted as GLSL (an invalid tree)";
    return false;
  }
  std::string source = this->Writer->GetSource();
  if (source != this->Source || this->SourceVersion == 0)
  {
    this->Source.swap(source);
    ++this->SourceVersion;
  }
  this->Trees[0] = sdf;
  this->Trees[1] = colorSDF;
  this->Key.swap(key);
  return true;
}

//------------------------------------------------------------------------------
int vtkSDFSceneShader::GetNumberOfUniformValues()
{
  return this->Writer->GetNumberOfUniformValues();
}

//------------------------------------------------------------------------------
bool vtkSDFSceneShader::Upload(int index, vtkImageData* im, vtkTextureObject* texture)
{
  int dims[3];
  im->GetDimensions(dims);
  std::ostringstream msg;
  if (im->GetScalarType() != VTK_FLOAT || im->GetNumberOfScalarComponents() != 1)
  {
    msg << "SDF texture " << index << " must hold one float per point";
    this->LastError = msg.str();
    return false;
  }
  // One float channel, filtered trilinearly by the hardware; clamping to the edge
  // makes the outermost texels the image's boundary points.
  texture->SetInternalFormat(GL_R32F);
  texture->SetFormat(GL_RED);
  texture->SetDataType(GL_FLOAT);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  if (!texture->Create3DFromRaw(dims[0], dims[1], dims[2], 1, VTK_FLOAT, im->GetScalarPointer()))
  {
    msg << "Could not upload SDF texture " << index << " (" << dims[0] << " x " << dims[1] << " x "
        << dims[2] << ")";
    this->LastError = msg.str();
    return false;
  }
  ++this->NumberOfUploads;
  return true;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneShader::Bind(vtkOpenGLRenderWindow* win, vtkShaderProgram* program)
{
  this->Writer->CollectUniformValues(this->UniformValues);
  program->SetUniform1fv(
    "sdfP", static_cast<int>(this->UniformValues.size()), this->UniformValues.data());
  const size_t n = static_cast<size_t>(this->Writer->GetNumberOfTextures());
  this->FreeTextures(win, n);
  this->Textures.resize(n);
  bool ok = true;
  for (size_t i = 0; i < n; ++i)
  {
    vtkImageData* im = this->Writer->GetTexture(static_cast<int>(i));
    SceneTexture& t = this->Textures[i];
    if (!t.Texture)
    {
      t.Texture = vtkTextureObject::New();
    }
    t.Texture->SetContext(win);
    if (t.Image != im || t.Uploaded < im->GetMTime() || !t.Texture->GetHandle())
    {
      if (!this->Upload(static_cast<int>(i), im, t.Texture))
      {
        ok = false;
        continue;
      }
      t.Image = im;
      t.Uploaded = im->GetMTime();
    }
    t.Texture->Activate();
    program->SetUniformi(
      vtkSDFGLSLWriter::GetTextureName(static_cast<int>(i)).c_str(), t.Texture->GetTextureUnit());
  }
  return this->BindData(win, program) && ok;
}

//------------------------------------------------------------------------------
bool vtkSDFSceneShader::BindData(vtkOpenGLRenderWindow* win, vtkShaderProgram* program)
{
  const int n = this->Writer->GetNumberOfData();
  if (static_cast<int>(this->Data.size()) != n)
  {
    this->FreeData(win);
    this->Data.resize(static_cast<size_t>(n));
  }
  const int width = vtkSDFGLSLWriter::GetDataWidth();
  bool ok = true;
  for (int k = 0; k < n; ++k)
  {
    SceneData& data = this->Data[static_cast<size_t>(k)];
    this->Writer->CollectData(k, this->DataValues);
    if (!data.Texture)
    {
      data.Texture = vtkTextureObject::New();
    }
    data.Texture->SetContext(win);
    if (data.Uploaded != this->DataValues || !data.Texture->GetHandle())
    {
      const int height =
        static_cast<int>(this->DataValues.size() / (4 * static_cast<size_t>(width)));
      data.Texture->SetInternalFormat(GL_RGBA32F);
      data.Texture->SetFormat(GL_RGBA);
      data.Texture->SetDataType(GL_FLOAT);
      data.Texture->SetMinificationFilter(vtkTextureObject::Nearest);
      data.Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      if (height < 1 ||
        !data.Texture->Create2DFromRaw(width, height, 4, VTK_FLOAT, this->DataValues.data()))
      {
        std::ostringstream msg;
        msg << "Could not upload SDF data texture " << k << " (" << width << " x " << height << ")";
        this->LastError = msg.str();
        data.Uploaded.clear();
        ok = false;
        continue;
      }
      data.Uploaded = this->DataValues;
      ++this->NumberOfUploads;
    }
    data.Texture->Activate();
    program->SetUniformi(vtkSDFGLSLWriter::GetDataName(k).c_str(), data.Texture->GetTextureUnit());
  }
  return ok;
}

//------------------------------------------------------------------------------
void vtkSDFSceneShader::FreeData(vtkWindow* win)
{
  for (SceneData& data : this->Data)
  {
    if (data.Texture)
    {
      if (win)
      {
        data.Texture->ReleaseGraphicsResources(win);
      }
      data.Texture->Delete();
    }
  }
  this->Data.clear();
}

//------------------------------------------------------------------------------
void vtkSDFSceneShader::Deactivate()
{
  for (SceneTexture& t : this->Textures)
  {
    if (t.Texture)
    {
      t.Texture->Deactivate();
    }
  }
  for (SceneData& data : this->Data)
  {
    if (data.Texture)
    {
      data.Texture->Deactivate();
    }
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneShader::FreeTextures(vtkWindow* win, size_t keep)
{
  for (size_t i = keep; i < this->Textures.size(); ++i)
  {
    if (this->Textures[i].Texture)
    {
      if (win)
      {
        this->Textures[i].Texture->ReleaseGraphicsResources(win);
      }
      this->Textures[i].Texture->Delete();
    }
  }
  if (keep < this->Textures.size())
  {
    this->Textures.resize(keep);
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneShader::ReleaseGraphicsResources(vtkWindow* win)
{
  this->FreeTextures(win, 0);
  this->FreeData(win);
  this->Writer->Reset();
  this->Trees[0] = this->Trees[1] = nullptr;
  this->Key.clear();
  this->Source.clear();
}

//------------------------------------------------------------------------------
void vtkSDFSceneShader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "InlineConstants: " << this->InlineConstants << "\n";
  os << indent << "SourceVersion: " << this->SourceVersion << "\n";
  os << indent << "Textures: " << this->Textures.size() << "\n";
  os << indent << "NumberOfUploads: " << this->NumberOfUploads << "\n";
}
