// vtkSDFSceneShader on its own: a probe shader evaluates the emitted sdfMap at four points
// into a float framebuffer, so each check reads what the GPU samples (against the C++
// evaluation of the same tree), and the upload counter says what went to the GPU: a
// modified or another grid is uploaded, an unchanged one is not, two helpers keep their
// scenes apart, and the source version moves only when the GLSL changes.
#include "SDFRenderTestUtilities.h"

#include "vtkFloatArray.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkSDFGrid.h"
#include "vtkSDFSceneShader.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <memory>

namespace
{
using namespace sdftest;
using SDFSceneShader = RenderTest;

constexpr int NumberOfProbes = 4;

/** The probe points: x = -0.4, 0, 0.4, 0.8 on a line off the axes. */
void ProbePoint(int i, double p[3])
{
  p[0] = -0.6 + 1.6 * (i + 0.5) / NumberOfProbes;
  p[1] = 0.1;
  p[2] = -0.05;
}

/** A 17^3 grid over [-1, 1]^3 of the distance to the sphere (centre cx on x, radius r). */
vtkSmartPointer<vtkImageData> SphereImage(double cx, double r)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(17, 17, 17);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(0.125, 0.125, 0.125);
  vtkNew<vtkFloatArray> values;
  values->SetName("distance");
  values->SetNumberOfValues(image->GetNumberOfPoints());
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    values->SetValue(id, static_cast<float>(std::hypot(x[0] - cx, x[1], x[2]) - r));
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

vtkSmartPointer<vtkSDFGrid> SphereGrid(double cx, double r)
{
  auto grid = vtkSmartPointer<vtkSDFGrid>::New();
  grid->SetImage(SphereImage(cx, r));
  return grid;
}

/** The C++ values of the tree at the probe points. */
std::vector<float> Expected(vtkSDFNode* sdf)
{
  std::vector<float> values;
  for (int i = 0; i < NumberOfProbes; ++i)
  {
    double p[3];
    ProbePoint(i, p);
    values.push_back(static_cast<float>(sdf->FunctionValue(p)));
  }
  return values;
}

/** A quad shader writing sdfMap at the probe points into a 4 x 1 RGBA32F target. */
class Probe
{
public:
  Probe(vtkOpenGLRenderWindow* win, const std::string& scene)
    : Window(win)
  {
    const std::string fs = "//VTK::System::Dec\n//VTK::Output::Dec\nin vec2 texCoord;\n" + scene +
      "void main()\n{\n  vec3 p = vec3(-0.6 + 1.6 * texCoord.x, 0.1, -0.05);\n"
      "  gl_FragData[0] = vec4(sdfMap(p), 0.0, 0.0, 1.0);\n}\n";
    this->Quad.reset(new vtkOpenGLQuadHelper(win, nullptr, fs.c_str(), ""));
    this->Target->SetContext(win);
    this->Target->SetInternalFormat(GL_RGBA32F);
    this->Target->SetFormat(GL_RGBA);
    this->Target->SetDataType(GL_FLOAT);
    this->Target->Create2D(NumberOfProbes, 1, 4, VTK_FLOAT, false);
    this->Framebuffer->SetContext(win);
    win->GetState()->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->AddColorAttachment(0, this->Target);
    this->Framebuffer->ActivateDrawBuffers(1);
    win->GetState()->PopFramebufferBindings();
  }
  ~Probe()
  {
    this->Quad->ReleaseGraphicsResources(this->Window);
    this->Framebuffer->ReleaseGraphicsResources(this->Window);
    this->Target->ReleaseGraphicsResources(this->Window);
  }
  Probe(const Probe&) = delete;
  Probe& operator=(const Probe&) = delete;

  bool Compiled() const { return this->Quad->Program && this->Quad->Program->GetCompiled(); }

  /** Binds the helper's uniforms and textures, draws and reads the four values back. */
  std::vector<float> Run(vtkSDFSceneShader* shader)
  {
    vtkOpenGLState* state = this->Window->GetState();
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglEnableDisable depth(state, GL_DEPTH_TEST);
    vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglDisable(GL_BLEND);
    state->PushFramebufferBindings();
    this->Framebuffer->Bind();
    this->Framebuffer->ActivateDrawBuffers(1);
    state->vtkglViewport(0, 0, NumberOfProbes, 1);
    this->Window->GetShaderCache()->ReadyShaderProgram(this->Quad->Program);
    EXPECT_TRUE(shader->Bind(this->Window, this->Quad->Program)) << shader->GetLastError();
    this->Quad->Render();
    shader->Deactivate();
    this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
    this->Framebuffer->ActivateReadBuffer(0);
    std::vector<float> rgba(4 * NumberOfProbes);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, NumberOfProbes, 1, GL_RGBA, GL_FLOAT, rgba.data());
    state->PopFramebufferBindings();
    std::vector<float> values;
    for (int i = 0; i < NumberOfProbes; ++i)
    {
      values.push_back(rgba[4 * i]);
    }
    return values;
  }

private:
  vtkOpenGLRenderWindow* Window;
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkNew<vtkTextureObject> Target;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
};

/** The GPU's values match the C++ ones (the hardware's trilinear weights are 8-bit). */
::testing::AssertionResult SameValues(const std::vector<float>& gpu, const std::vector<float>& cpu)
{
  for (size_t i = 0; i < cpu.size(); ++i)
  {
    if (!(std::abs(gpu[i] - cpu[i]) < 5e-3f))
    {
      return ::testing::AssertionFailure()
        << "probe " << i << ": the GPU samples " << gpu[i] << ", the tree's value is " << cpu[i];
    }
  }
  return ::testing::AssertionSuccess();
}

/** A live context: an offscreen window that rendered once. */
vtkSmartPointer<vtkRenderWindow> Context()
{
  auto win = MakeWindow(16, 16);
  AddRenderer(win);
  win->Render();
  win->MakeCurrent();
  return win;
}

vtkOpenGLRenderWindow* GL(vtkRenderWindow* win)
{
  return static_cast<vtkOpenGLRenderWindow*>(win);
}

TEST_F(SDFSceneShader, AnUnchangedGridIsUploadedOnceAModifiedOneAgain)
{
  auto win = Context();
  auto grid = SphereGrid(0.0, 0.5);
  vtkNew<vtkSDFSceneShader> shader;
  ASSERT_TRUE(shader->Update(grid)) << shader->GetLastError();
  const unsigned long version = shader->GetSourceVersion();
  EXPECT_NE(version, 0u);
  Probe probe(GL(win), shader->GetSource());
  ASSERT_TRUE(probe.Compiled());
  const std::vector<float> before = probe.Run(shader);
  EXPECT_TRUE(SameValues(before, Expected(grid)));
  EXPECT_EQ(shader->GetNumberOfUploads(), 1);
  for (int frame = 0; frame < 3; ++frame)
  {
    ASSERT_TRUE(shader->Update(grid));
    EXPECT_TRUE(SameValues(probe.Run(shader), Expected(grid)));
  }
  EXPECT_EQ(shader->GetNumberOfUploads(), 1) << "an unchanged grid went up again";
  EXPECT_EQ(shader->GetSourceVersion(), version);

  // New values in the same image: one upload, and the GPU samples them.
  auto* values = vtkFloatArray::SafeDownCast(grid->GetImage()->GetPointData()->GetScalars());
  ASSERT_NE(values, nullptr);
  for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
  {
    values->SetValue(i, values->GetValue(i) - 0.25f);
  }
  values->Modified();
  grid->GetImage()->Modified();
  ASSERT_TRUE(shader->Update(grid));
  const std::vector<float> after = probe.Run(shader);
  EXPECT_TRUE(SameValues(after, Expected(grid)));
  EXPECT_NEAR(after[1], before[1] - 0.25f, 5e-3f) << "the modified grid was not uploaded";
  EXPECT_EQ(shader->GetNumberOfUploads(), 2);
  EXPECT_EQ(shader->GetSourceVersion(), version) << "new values need no new shader";
}

TEST_F(SDFSceneShader, TwoScenesBoundInTurnKeepTheirTextures)
{
  auto win = Context();
  auto gridA = SphereGrid(0.0, 0.5);
  auto gridB = SphereGrid(0.3, 0.2);
  vtkNew<vtkSDFSceneShader> shaderA;
  vtkNew<vtkSDFSceneShader> shaderB;
  ASSERT_TRUE(shaderA->Update(gridA));
  ASSERT_TRUE(shaderB->Update(gridB));
  // Two grids of one structure: one source, so one probe program serves both.
  ASSERT_EQ(shaderA->GetSource(), shaderB->GetSource());
  Probe probe(GL(win), shaderA->GetSource());
  ASSERT_TRUE(probe.Compiled());
  ASSERT_FALSE(SameValues(Expected(gridA), Expected(gridB))) << "the scenes must differ";
  for (int turn = 0; turn < 3; ++turn)
  {
    EXPECT_TRUE(SameValues(probe.Run(shaderA), Expected(gridA))) << "turn " << turn;
    EXPECT_TRUE(SameValues(probe.Run(shaderB), Expected(gridB))) << "turn " << turn;
  }
  EXPECT_EQ(shaderA->GetNumberOfUploads(), 1);
  EXPECT_EQ(shaderB->GetNumberOfUploads(), 1);

  // One helper given the scenes in turn: each change of tree is one upload.
  vtkNew<vtkSDFSceneShader> shared;
  for (int turn = 0; turn < 2; ++turn)
  {
    for (vtkSDFGrid* grid : { gridA.GetPointer(), gridB.GetPointer() })
    {
      ASSERT_TRUE(shared->Update(grid));
      EXPECT_TRUE(SameValues(probe.Run(shared), Expected(grid))) << "turn " << turn;
      EXPECT_TRUE(SameValues(probe.Run(shared), Expected(grid))) << "turn " << turn;
    }
  }
  EXPECT_EQ(shared->GetNumberOfUploads(), 4);
  EXPECT_EQ(shared->GetSourceVersion(), 1u) << "the same source counted as a new one";
}

TEST_F(SDFSceneShader, ReleasedResourcesAreUploadedAgain)
{
  auto win = Context();
  auto grid = SphereGrid(0.0, 0.5);
  vtkNew<vtkSDFSceneShader> shader;
  ASSERT_TRUE(shader->Update(grid));
  const unsigned long version = shader->GetSourceVersion();
  {
    Probe probe(GL(win), shader->GetSource());
    EXPECT_TRUE(SameValues(probe.Run(shader), Expected(grid)));
  }
  shader->ReleaseGraphicsResources(win);
  EXPECT_TRUE(shader->GetSource().empty());
  ASSERT_TRUE(shader->Update(grid));
  EXPECT_NE(shader->GetSourceVersion(), version) << "a released shader must be rebuilt";
  Probe probe(GL(win), shader->GetSource());
  EXPECT_TRUE(SameValues(probe.Run(shader), Expected(grid)));
  EXPECT_EQ(shader->GetNumberOfUploads(), 2);
}

// The source follows the tree's structure; with InlineConstants also the constants.
TEST_F(SDFSceneShader, TheSourceChangesWithTheStructureAndInlinedConstants)
{
  auto ball = vtkSmartPointer<vtkSDFSphere>::New();
  ball->SetRadius(0.5);
  auto scene = vtkSmartPointer<vtkSDFBoolean>::New();
  scene->AddChild(ball);
  scene->AddChild(SphereGrid(0.3, 0.2));
  vtkNew<vtkSDFSceneShader> shader;
  ASSERT_TRUE(shader->Update(ball));
  const unsigned long one = shader->GetSourceVersion();
  ASSERT_TRUE(shader->Update(scene));
  const unsigned long two = shader->GetSourceVersion();
  EXPECT_NE(two, one);
  EXPECT_NE(shader->GetSource().find("sampler3D"), std::string::npos);
  ball->SetRadius(0.6);
  ASSERT_TRUE(shader->Update(scene));
  EXPECT_EQ(shader->GetSourceVersion(), two) << "a uniform's value changed the source";

  shader->InlineConstantsOn();
  ASSERT_TRUE(shader->Update(scene));
  const unsigned long inlined = shader->GetSourceVersion();
  EXPECT_NE(inlined, two);
  EXPECT_NE(shader->GetSource().find("(0.600000024)"), std::string::npos);
  ball->SetRadius(0.7);
  ASSERT_TRUE(shader->Update(scene));
  EXPECT_NE(shader->GetSourceVersion(), inlined) << "an inlined constant's edit was missed";
  EXPECT_NE(shader->GetSource().find("(0.699999988)"), std::string::npos);
}

TEST_F(SDFSceneShader, BadTreesAreErrors)
{
  vtkNew<vtkSDFSceneShader> shader;
  EXPECT_FALSE(shader->Update(nullptr));
  EXPECT_NE(std::string(shader->GetLastError()).find("No SDF"), std::string::npos);
  auto empty = vtkSmartPointer<vtkSDFBoolean>::New(); // a union needs children
  std::string msg;
  ASSERT_FALSE(empty->Validate(msg));
  EXPECT_FALSE(shader->Update(empty));
  EXPECT_NE(std::string(shader->GetLastError()).find("invalid tree"), std::string::npos);
  EXPECT_EQ(shader->GetSourceVersion(), 0u);
}
}
