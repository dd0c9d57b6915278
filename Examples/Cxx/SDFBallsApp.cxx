#include "SDFBallsApp.h"

#include "vtkActor.h"
#include "vtkAppendPolyData.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSDFBoolean.h"
#include "vtkSDFDefaultScene.h"
#include "vtkSDFParticleFilter.h"
#include "vtkSDFPlane.h"
#include "vtkSDFScene.h"
#include "vtkSDFSceneImporter.h"

namespace
{
// The default scene's ground prop is a polydata plane at this height, not part of its SDF.
const double GroundHeight = -20.5;
// Steps the filter advertises; the app re-seeds it from its output when they run out.
const int StepsPerRun = 3600;
const double EmitterBox[6] = { -8.0, 8.0, 22.0, 30.0, -8.0, 8.0 };

void SilenceErrors(vtkObject* object)
{
  // Errors are reported once through GetError(); the importer also logs them itself.
  vtkNew<vtkCallbackCommand> quiet;
  object->AddObserver(vtkCommand::ErrorEvent, quiet);
}
}

//------------------------------------------------------------------------------
SDFBallsApp::SDFBallsApp(const Options& options)
  : Opts(options)
{
}

SDFBallsApp::~SDFBallsApp() = default;

//------------------------------------------------------------------------------
bool SDFBallsApp::Initialize()
{
  this->Scene.TakeReference(vtkSDFDefaultScene::CreateScene());
  this->SceneTime = this->Scene->GetTime();
  this->Window = vtkSmartPointer<vtkRenderWindow>::New();
  this->Window->SetOffScreenRendering(this->Opts.Offscreen ? 1 : 0);
  this->Importer = vtkSmartPointer<vtkSDFSceneImporter>::New();
  this->Importer->SetScene(this->Scene);
  this->Importer->SetRenderWindow(this->Window);
  SilenceErrors(this->Importer);
  this->Importer->Read();
  if (*this->Importer->GetLastError())
  {
    this->Error =
      std::string("could not import the default scene: ") + this->Importer->GetLastError();
    return false;
  }
  this->Window->SetSize(this->Opts.Width, this->Opts.Height);
  this->Window->SetWindowName("SDFTrace balls (space: pause, r: reset, d: drop)");

  this->Filter = vtkSmartPointer<vtkSDFParticleFilter>::New();
  this->ConfigureFilter(this->Filter, this->Opts.Balls);
  this->Filter->SetRenderWindow(this->Window); // one OpenGL context for physics and drawing

  vtkNew<vtkOpenGLSphereMapper> mapper;
  mapper->SetInputConnection(this->Filter->GetOutputPort());
  mapper->SetScaleArray("Radius");
  mapper->ScalarVisibilityOff();
  this->BallActor = vtkSmartPointer<vtkActor>::New();
  this->BallActor->SetMapper(mapper);
  this->BallActor->GetProperty()->SetColor(0.85, 0.88, 0.95);
  this->BallActor->GetProperty()->SetSpecular(0.4);
  this->Importer->GetRenderer()->AddActor(this->BallActor);

  this->Interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
  this->Interactor->SetRenderWindow(this->Window);
  this->TimerCommand = vtkSmartPointer<vtkCallbackCommand>::New();
  this->TimerCommand->SetCallback(&SDFBallsApp::OnTimer);
  this->TimerCommand->SetClientData(this);
  this->Interactor->AddObserver(vtkCommand::TimerEvent, this->TimerCommand);
  // Above the interactor style's priority (0), so that 'r' resets the balls, not the camera.
  this->CharCommand = vtkSmartPointer<vtkCallbackCommand>::New();
  this->CharCommand->SetCallback(&SDFBallsApp::OnChar);
  this->CharCommand->SetClientData(this);
  this->Interactor->AddObserver(vtkCommand::CharEvent, this->CharCommand, 1.0);

  this->Restart(nullptr, 0);
  return this->Error.empty();
}

//------------------------------------------------------------------------------
void SDFBallsApp::ConfigureFilter(vtkSDFParticleFilter* filter, vtkIdType balls) const
{
  if (!this->ColliderScene)
  {
    // Its own copy of the scene's tree: the filter sets the time of the tree it steps on, the
    // importer that of the tree it draws.
    auto* self = const_cast<SDFBallsApp*>(this);
    self->ColliderScene.TakeReference(vtkSDFDefaultScene::CreateScene());
  }
  vtkNew<vtkSDFPlane> ground;
  ground->SetNormal(0.0, 1.0, 0.0);
  ground->SetOffset(GroundHeight);
  vtkNew<vtkSDFBoolean> collider;
  collider->AddChild(this->ColliderScene->GetSDF());
  collider->AddChild(ground);
  filter->SetSDF(collider);
  filter->SetUseGPU(this->Opts.GPU);
  filter->SetNumberOfParticles(balls);
  filter->SetEmitterBounds(
    EmitterBox[0], EmitterBox[1], EmitterBox[2], EmitterBox[3], EmitterBox[4], EmitterBox[5]);
  filter->SetRadiusRange(0.15, 0.25);
  filter->SetRestitution(0.5);
  filter->SetFriction(0.3);
  filter->SetNumberOfTimeSteps(StepsPerRun);
  filter->SetCheckpointInterval(0); // the app only steps forward
  filter->SetSDFTimeOffset(this->SceneTime);
}

//------------------------------------------------------------------------------
double SDFBallsApp::GetTimeStep() const
{
  return this->Filter->GetTimeStep();
}

double SDFBallsApp::GetSDFTime() const
{
  return this->SceneTime + this->Step * this->GetTimeStep();
}

vtkActor* SDFBallsApp::GetSDFActor() const
{
  return this->Importer->GetSDFActor();
}

vtkSDFParticleFilter* SDFBallsApp::GetFilter() const
{
  return this->Filter;
}

vtkSDFSceneImporter* SDFBallsApp::GetImporter() const
{
  return this->Importer;
}

vtkRenderWindow* SDFBallsApp::GetRenderWindow() const
{
  return this->Window;
}

vtkRenderWindowInteractor* SDFBallsApp::GetInteractor() const
{
  return this->Interactor;
}

vtkActor* SDFBallsApp::GetBallActor() const
{
  return this->BallActor;
}

//------------------------------------------------------------------------------
void SDFBallsApp::AdvanceFilter()
{
  if (this->Step - this->BaseStep >= StepsPerRun)
  {
    vtkNew<vtkPolyData> state;
    state->DeepCopy(this->Filter->GetOutput());
    this->Restart(state, this->Step);
  }
  const int local = this->Step - this->BaseStep;
  if (!this->Filter->UpdateTimeStep(local * this->GetTimeStep()))
  {
    this->Error = "the particle filter failed at step " + std::to_string(this->Step);
  }
}

void SDFBallsApp::Restart(vtkPolyData* seeds, int step)
{
  this->BaseStep = step;
  this->Step = step;
  this->Filter->SetSeedsData(seeds);
  this->Filter->SetSDFTimeOffset(this->SceneTime + step * this->GetTimeStep());
  this->Filter->Reset();
  this->AdvanceFilter();
  this->Importer->UpdateTimeStep(this->GetSDFTime());
}

//------------------------------------------------------------------------------
void SDFBallsApp::Tick()
{
  if (!this->Paused)
  {
    ++this->Step;
    this->AdvanceFilter();
    this->Importer->UpdateTimeStep(this->GetSDFTime());
  }
  this->Importer->GetRenderer()->ResetCameraClippingRange();
  this->Window->Render();
}

void SDFBallsApp::Reset()
{
  this->Restart(nullptr, 0);
}

void SDFBallsApp::Drop()
{
  // The new balls: a CPU filter's step 0 places them in the emitter box, clear of the SDF as
  // it is now.
  vtkNew<vtkSDFParticleFilter> emitter;
  this->ConfigureFilter(emitter, this->Opts.DropCount);
  emitter->SetUseGPU(false);
  emitter->SetRandomSeed(1000 + ++this->Drops);
  emitter->SetSDFTimeOffset(this->GetSDFTime());
  emitter->UpdateTimeStep(0.0);

  vtkNew<vtkAppendPolyData> all;
  all->AddInputData(this->Filter->GetOutput());
  all->AddInputData(emitter->GetOutput());
  all->Update();
  vtkNew<vtkPolyData> seeds;
  seeds->DeepCopy(all->GetOutput());
  this->Restart(seeds, this->Step);
}

//------------------------------------------------------------------------------
int SDFBallsApp::Start()
{
  this->Interactor->Initialize();
  this->Interactor->CreateRepeatingTimer(16);
  this->Tick();
  this->Interactor->Start();
  return this->Error.empty() ? 0 : 1;
}

void SDFBallsApp::OnTimer(vtkObject*, unsigned long, void* client, void*)
{
  static_cast<SDFBallsApp*>(client)->Tick();
}

void SDFBallsApp::OnChar(vtkObject* caller, unsigned long, void* client, void*)
{
  auto* app = static_cast<SDFBallsApp*>(client);
  auto* iren = static_cast<vtkRenderWindowInteractor*>(caller);
  switch (iren->GetKeyCode())
  {
    case ' ':
      app->TogglePause();
      break;
    case 'r':
    case 'R':
      app->Reset();
      break;
    case 'd':
    case 'D':
      app->Drop();
      break;
    default:
      return; // q, Escape and the rest: the interactor style's
  }
  app->CharCommand->AbortFlagOn();
  app->Window->Render();
}
