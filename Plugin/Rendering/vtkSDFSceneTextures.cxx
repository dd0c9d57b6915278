#include "vtkSDFSceneTextures.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkSDFGLSLWriter.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkSDFSceneTextures);

//------------------------------------------------------------------------------
vtkSDFSceneTextures::~vtkSDFSceneTextures()
{
  for (SceneTexture& t : this->Textures)
  {
    t.Texture->Delete();
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneTextures::Bind(
  vtkSDFGLSLWriter* writer, vtkOpenGLRenderWindow* win, vtkShaderProgram* program)
{
  const size_t n = static_cast<size_t>(writer->GetNumberOfTextures());
  for (size_t i = n; i < this->Textures.size(); ++i)
  {
    this->Textures[i].Texture->ReleaseGraphicsResources(win);
    this->Textures[i].Texture->Delete();
  }
  this->Textures.resize(n);
  for (size_t i = 0; i < n; ++i)
  {
    vtkImageData* im = writer->GetTexture(static_cast<int>(i));
    SceneTexture& t = this->Textures[i];
    if (!t.Texture)
    {
      t.Texture = vtkTextureObject::New();
    }
    t.Texture->SetContext(win);
    if (t.Image != im || t.Uploaded < im->GetMTime() || !t.Texture->GetHandle())
    {
      int dims[3];
      im->GetDimensions(dims);
      if (im->GetScalarType() != VTK_FLOAT || im->GetNumberOfScalarComponents() != 1)
      {
        vtkErrorMacro(<< "SDF texture " << i << " must hold one float per point");
        continue;
      }
      // One float channel, filtered trilinearly by the hardware; clamping to the edge
      // makes the outermost texels the image's boundary points.
      t.Texture->SetInternalFormat(GL_R32F);
      t.Texture->SetFormat(GL_RED);
      t.Texture->SetDataType(GL_FLOAT);
      t.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
      t.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
      t.Texture->SetWrapR(vtkTextureObject::ClampToEdge);
      t.Texture->SetMinificationFilter(vtkTextureObject::Linear);
      t.Texture->SetMagnificationFilter(vtkTextureObject::Linear);
      if (!t.Texture->Create3DFromRaw(
            dims[0], dims[1], dims[2], 1, VTK_FLOAT, im->GetScalarPointer()))
      {
        vtkErrorMacro(<< "Could not upload SDF texture " << i << " (" << dims[0] << " x " << dims[1]
                      << " x " << dims[2] << ")");
        continue;
      }
      t.Image = im;
      t.Uploaded = im->GetMTime();
    }
    t.Texture->Activate();
    program->SetUniformi(
      vtkSDFGLSLWriter::GetTextureName(static_cast<int>(i)).c_str(), t.Texture->GetTextureUnit());
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneTextures::Deactivate()
{
  for (SceneTexture& t : this->Textures)
  {
    if (t.Texture)
    {
      t.Texture->Deactivate();
    }
  }
}

//------------------------------------------------------------------------------
void vtkSDFSceneTextures::ReleaseGraphicsResources(vtkWindow* win)
{
  for (SceneTexture& t : this->Textures)
  {
    t.Texture->ReleaseGraphicsResources(win);
    t.Texture->Delete();
  }
  this->Textures.clear();
}

//------------------------------------------------------------------------------
void vtkSDFSceneTextures::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Textures: " << this->Textures.size() << "\n";
}
