/**
 * @class   SDFBallsApp
 * @brief   The physics-then-render loop as an interactive program: a render window
 *          interactor's timer advances vtkSDFParticleFilter one step and the default
 *          scene's time by the same step, then renders the balls and the SDF in one window.
 *
 * The scene is the embedded default scene (vtkSDFDefaultScene) imported by
 * vtkSDFSceneImporter; the balls collide with a separate copy of its SDF joined to the
 * ground's half-space, and are drawn by vtkOpenGLSphereMapper, whose impostors write
 * their depth, so balls and the sphere-traced SDF occlude each other.
 *
 * Keys (CharEvent, taken before the interactor style sees them): space pauses and resumes,
 * r resets to the first balls and the scene's own time, d drops DropCount more balls from
 * the emitter box; q and Escape quit as in any VTK window. After a drop the simulation goes
 * on from the balls' current positions and velocities plus the new ones (the filter's
 * seeds), at the same time.
 *
 * Example: Examples/Cxx/InteractiveBalls.cxx; the same in Python:
 * Examples/Python/interactive_balls.py.
 * Tests: Testing/Particles/TestSDFBallsApp.cxx
 */
#ifndef SDFBallsApp_h
#define SDFBallsApp_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkActor;
class vtkCallbackCommand;
class vtkObject;
class vtkPolyData;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkSDFParticleFilter;
class vtkSDFScene;
class vtkSDFSceneImporter;

class SDFBallsApp
{
public:
  struct Options
  {
    bool Offscreen = false;
    bool GPU = true;
    vtkIdType Balls = 2000;    // balls at the start
    vtkIdType DropCount = 500; // balls each drop adds
    int Width = 800, Height = 600;
  };

  explicit SDFBallsApp(const Options& options);
  ~SDFBallsApp();
  SDFBallsApp(const SDFBallsApp&) = delete;
  SDFBallsApp& operator=(const SDFBallsApp&) = delete;

  /** Imports the scene and builds the pipeline; false (GetError() says why) on failure. */
  bool Initialize();

  /** One tick (what a TimerEvent does): unless paused, one step of balls and SDF, then a render. */
  void Tick();
  void TogglePause() { this->Paused = !this->Paused; }
  /** Back to the first balls, step 0 and the scene's own time. */
  void Reset();
  /** DropCount more balls from the emitter box, the others going on where they are. */
  void Drop();

  /** Steps since the start (or the last reset), and the SDF's time after them. */
  int GetStep() const { return this->Step; }
  double GetSDFTime() const;
  double GetTimeStep() const;
  bool IsPaused() const { return this->Paused; }
  const std::string& GetError() const { return this->Error; }

  /**
   * Configures a filter the way the app's is, for `balls` emitted balls with the scene's
   * collider (the test's reference run).
   */
  void ConfigureFilter(vtkSDFParticleFilter* filter, vtkIdType balls) const;

  vtkSDFParticleFilter* GetFilter() const;
  vtkSDFSceneImporter* GetImporter() const;
  vtkRenderWindow* GetRenderWindow() const;
  vtkRenderWindowInteractor* GetInteractor() const;
  vtkActor* GetBallActor() const;
  vtkActor* GetSDFActor() const;

  /** Interactive: a 16 ms repeating timer and the interactor's event loop. */
  int Start();

private:
  static void OnTimer(vtkObject* caller, unsigned long event, void* client, void* data);
  static void OnChar(vtkObject* caller, unsigned long event, void* client, void* data);
  /** Restarts the filter from `seeds` (null: the emitter) at app step `step`. */
  void Restart(vtkPolyData* seeds, int step);
  void AdvanceFilter();

  Options Opts;
  std::string Error;
  int Step = 0;
  int BaseStep = 0; // the app step at which the filter's current seeds start
  int Drops = 0;
  bool Paused = false;
  double SceneTime = 0.0; // the scene's own time, the SDF's at step 0
  vtkSmartPointer<vtkSDFScene> Scene;
  vtkSmartPointer<vtkSDFScene> ColliderScene;
  vtkSmartPointer<vtkSDFSceneImporter> Importer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderWindowInteractor> Interactor;
  vtkSmartPointer<vtkSDFParticleFilter> Filter;
  vtkSmartPointer<vtkActor> BallActor;
  vtkSmartPointer<vtkCallbackCommand> TimerCommand;
  vtkSmartPointer<vtkCallbackCommand> CharCommand;
};

#endif
