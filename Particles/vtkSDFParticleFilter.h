/**
 * @class   vtkSDFParticleFilter
 * @brief   Balls falling, bouncing and resting against an SDF scene, one vtkPolyData per
 *          time step, on the GPU or on the CPU.
 *
 * Each ball is a sphere (centre, radius, velocity) that collides with the SDF: contact
 * when the distance at its centre is below its radius, normal from the SDF gradient at
 * the centre, velocity reflected with Restitution and Coulomb Friction, the ball pushed
 * out along the normal (PushOutIterations times, for concave corners). The motion of
 * each sub-step is sphere traced from the old to the new centre, so fast balls do not
 * tunnel through thin walls, and resting contact does not jitter. Balls collide with each
 * other only with BallCollisions on. The step is written once, in
 * Shaders/particles/sdfParticleStep.glsl, which the GPU pass and the CPU reference both
 * compile.
 *
 * Inputs:
 * - the SDF: SetSDF(node), or port 0 (optional): any data object carrying the SDF in its
 *   field data (vtkSDFFieldData: the output of the SDF sources and filters); SetSDF()
 *   takes precedence.
 * - port 1 (optional): a vtkPointSet of seed points, with optional point arrays
 *   "Velocity" (3 components) and "Radius" (1 component). Without it (or with no points
 *   and NumberOfParticles > 0) the built-in emitter places NumberOfParticles balls in a
 *   box (EmitterBounds) or a ball (EmitterCenter, EmitterRadius), radii uniform in
 *   RadiusRange, from RandomSeed; emitted balls are placed outside the SDF when they can
 *   be. Missing velocities are InitialVelocity, missing radii drawn from RadiusRange.
 *
 * Output: a vtkPolyData with one point and one vertex cell per ball, point arrays
 * "Velocity" (3), "Radius" and "Id" (the seed point's index, or the emitted ball's; emitted balls
 * are numbered along a Z-order curve through the emitter, so that balls near in memory are
 * near in space and their SDF evaluations take the same branches). The output
 * advertises NumberOfTimeSteps + 1 time steps 0, TimeStep, 2 TimeStep, ... (TIME_STEPS), so VTK and
 * ParaView animate it; a request for time t gives step round(t / TimeStep). The filter keeps its
 * last state and steps forward; a request for an earlier time restarts from the nearest checkpoint
 * (every CheckpointInterval steps, within CheckpointMemoryLimit) or from the start. Any change of
 * parameters, seeds or SDF restarts the simulation. With AnimateSDF on, time-dependent SDF
 * parameters follow the simulation time (plus SDFTimeOffset), evaluated at the end of each step, so
 * the balls of step k rest on the SDF as it is drawn at time k * TimeStep.
 *
 * UseGPU on (the default): two sets of two RGBA32F textures, ping-pong fragment passes
 * in the render window given by SetRenderWindow(), or in an offscreen one it makes
 * itself. At most GL_MAX_TEXTURE_SIZE^2 balls (MaximumTextureSize lowers the limit).
 * UseGPU off: the CPU reference, multithreaded with vtkSMPTools.
 *
 * Pieces (MPI ranks under pvbatch or pvserver): without BallCollisions balls do not
 * interact, so each of N pieces builds the whole initial state from the seeds or the
 * emitter and simulates its own contiguous run of about 1/N of the balls (in the emitter's
 * order, which follows a Z curve through space); its "Id"s are the balls' global indices.
 * The union of the pieces is the one-piece output, on the CPU path bit for bit
 * (TestSDFParticleFilter.PiecesTogetherAreTheWholeRun, Testing/ParaView/test_particles.py
 * under mpiexec -np 2 and 4). A piece beyond the number of balls is empty. With
 * BallCollisions on, every ball can touch every other: each piece simulates all the balls
 * and outputs the same run of them as without (no speed-up; the union is still the
 * one-piece output, TestSDFBallCollisions.PiecesSimulateEveryBall).
 *
 * Bad input (no balls, non-finite positions or velocities, non-positive radii, time step
 * or sub-steps, too many balls) makes RequestData fail with an error naming it.
 *
 * Example: Examples/Python/particles_default_scene.py; `sdftrace simulate`.
 * Tests: Testing/Particles/TestSDFParticleFilter.cxx
 */
#ifndef vtkSDFParticleFilter_h
#define vtkSDFParticleFilter_h

#include "SDFTraceParticlesModule.h" // export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // std::unique_ptr
#include <string> // std::string

class vtkRenderWindow;
class vtkSDFNode;

class SDFTRACEPARTICLES_EXPORT vtkSDFParticleFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkSDFParticleFilter* New();
  vtkTypeMacro(vtkSDFParticleFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Emitter shapes. */
  enum EmitterShapes
  {
    EMITTER_BOX = 0,
    EMITTER_SPHERE = 1
  };

  ///@{
  /** The scene the balls collide with (takes precedence over port 0). */
  virtual void SetSDF(vtkSDFNode* sdf);
  vtkGetObjectMacro(SDF, vtkSDFNode);
  ///@}

  ///@{
  /** Port 0: a data object carrying the SDF in its field data (vtkSDFFieldData). */
  void SetSDFConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(0, output); }
  void SetSDFData(vtkDataObject* data) { this->SetInputData(0, data); }
  ///@}

  ///@{
  /** Port 1: the seed points (a vtkPointSet). */
  void SetSeedsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSeedsData(vtkDataObject* seeds) { this->SetInputData(1, seeds); }
  ///@}

  ///@{
  /** Number of advertised steps after the initial state (time steps 0 .. n). */
  vtkSetMacro(NumberOfTimeSteps, int);
  vtkGetMacro(NumberOfTimeSteps, int);
  ///@}

  ///@{
  /** Length of one time step (the output's time spacing), > 0. */
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  ///@}

  ///@{
  /** Sub-steps per time step, >= 1 (smaller steps: better contacts, slower). */
  vtkSetMacro(SubSteps, int);
  vtkGetMacro(SubSteps, int);
  ///@}

  ///@{
  /** Acceleration of every ball (default (0, -9.81, 0)). */
  vtkSetVector3Macro(Gravity, double);
  vtkGetVector3Macro(Gravity, double);
  ///@}

  ///@{
  /** Fraction of the normal velocity kept by a bounce, in [0, 1]. */
  vtkSetMacro(Restitution, double);
  vtkGetMacro(Restitution, double);
  ///@}

  ///@{
  /** Coulomb friction coefficient (>= 0): tangential change <= Friction * normal change. */
  vtkSetMacro(Friction, double);
  vtkGetMacro(Friction, double);
  ///@}

  ///@{
  /** Linear drag rate in 1/s (>= 0): v /= 1 + Damping * dt each sub-step. */
  vtkSetMacro(Damping, double);
  vtkGetMacro(Damping, double);
  ///@}

  ///@{
  /** Push-out passes per sub-step (>= 0): one per face of a concave corner. */
  vtkSetMacro(PushOutIterations, int);
  vtkGetMacro(PushOutIterations, int);
  ///@}

  ///@{
  /**
   * Ball-ball collisions (off by default): after each step's SDF collisions, a cell-list
   * pass resolves the overlaps between balls and exchanges their approach velocities
   * (equal masses) with BallRestitution in [0, 1], in BallCollisionIterations (>= 1)
   * Jacobi passes. The pass does not see the SDF: a ball its neighbours push into a wall
   * is pushed out by the next step. Both paths run the same passes
   * (Shaders/particles/sdfParticleCollide.glsl); on the GPU at most 2^24 texels.
   */
  vtkSetMacro(BallCollisions, bool);
  vtkGetMacro(BallCollisions, bool);
  vtkBooleanMacro(BallCollisions, bool);
  vtkSetMacro(BallRestitution, double);
  vtkGetMacro(BallRestitution, double);
  vtkSetMacro(BallCollisionIterations, int);
  vtkGetMacro(BallCollisionIterations, int);
  ///@}

  ///@{
  /** GPU ping-pong textures (on) or the multithreaded CPU reference (off). */
  vtkSetMacro(UseGPU, bool);
  vtkGetMacro(UseGPU, bool);
  vtkBooleanMacro(UseGPU, bool);
  ///@}

  ///@{
  /**
   * Time-dependent SDF parameters follow the simulation time (on) or keep the node's.
   * With it on, the step to k sees the SDF at SDFTimeOffset + k * TimeStep (a scene file's own
   * "time" is a natural offset); the output's times start at 0 either way.
   */
  vtkSetMacro(AnimateSDF, bool);
  vtkGetMacro(AnimateSDF, bool);
  vtkBooleanMacro(AnimateSDF, bool);
  vtkSetMacro(SDFTimeOffset, double);
  vtkGetMacro(SDFTimeOffset, double);
  ///@}

  ///@{
  /** Built-in emitter, used without seed points. */
  vtkSetMacro(NumberOfParticles, vtkIdType);
  vtkGetMacro(NumberOfParticles, vtkIdType);
  vtkSetClampMacro(EmitterShape, int, EMITTER_BOX, EMITTER_SPHERE);
  vtkGetMacro(EmitterShape, int);
  void SetEmitterShapeToBox() { this->SetEmitterShape(EMITTER_BOX); }
  void SetEmitterShapeToSphere() { this->SetEmitterShape(EMITTER_SPHERE); }
  vtkSetVector6Macro(EmitterBounds, double);
  vtkGetVector6Macro(EmitterBounds, double);
  vtkSetVector3Macro(EmitterCenter, double);
  vtkGetVector3Macro(EmitterCenter, double);
  vtkSetMacro(EmitterRadius, double);
  vtkGetMacro(EmitterRadius, double);
  vtkSetVector2Macro(RadiusRange, double);
  vtkGetVector2Macro(RadiusRange, double);
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  /** Velocity of emitted balls and of seeds without a "Velocity" array. */
  vtkSetVector3Macro(InitialVelocity, double);
  vtkGetVector3Macro(InitialVelocity, double);
  ///@}

  ///@{
  /** Checkpoints for backward requests: every n steps (0: none), within a memory limit. */
  vtkSetMacro(CheckpointInterval, int);
  vtkGetMacro(CheckpointInterval, int);
  /** In MiB. */
  vtkSetMacro(CheckpointMemoryLimit, double);
  vtkGetMacro(CheckpointMemoryLimit, double);
  ///@}

  ///@{
  /**
   * The window whose OpenGL context runs the GPU path; null (the default) makes an
   * offscreen one on first use. Share the window that renders the balls to keep one
   * context.
   */
  void SetRenderWindow(vtkRenderWindow* win);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /** Largest particle texture side (0: GL_MAX_TEXTURE_SIZE); side^2 balls fit. */
  vtkSetMacro(MaximumTextureSize, int);
  vtkGetMacro(MaximumTextureSize, int);
  ///@}

  /** The step the current state is at (-1 before the first execution). */
  vtkGetMacro(CurrentStep, int);

  /** Steps computed since the last restart (a benchmark's counter). */
  vtkGetMacro(StepsComputed, int);

  /** Number of balls simulated (after the first execution). */
  vtkIdType GetNumberOfBalls();

  /** Forgets the state and the checkpoints: the next request starts from the seeds. */
  void Reset();

  /** Frees the GPU resources (the state is kept on the CPU side). */
  void ReleaseGraphicsResources();

  /** Includes the SDF's modification time. */
  vtkMTimeType GetMTime() override;

protected:
  vtkSDFParticleFilter();
  ~vtkSDFParticleFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkSDFNode* SDF = nullptr;
  int NumberOfTimeSteps = 100;
  double TimeStep = 1.0 / 60.0;
  int SubSteps = 4;
  double Gravity[3] = { 0.0, -9.81, 0.0 };
  double Restitution = 0.5;
  double Friction = 0.3;
  double Damping = 0.0;
  int PushOutIterations = 8;
  bool BallCollisions = false;
  double BallRestitution = 0.5;
  int BallCollisionIterations = 4;
  bool UseGPU = true;
  bool AnimateSDF = true;
  double SDFTimeOffset = 0.0;
  vtkIdType NumberOfParticles = 1000;
  int EmitterShape = EMITTER_BOX;
  double EmitterBounds[6] = { -1.0, 1.0, 1.0, 2.0, -1.0, 1.0 };
  double EmitterCenter[3] = { 0.0, 1.5, 0.0 };
  double EmitterRadius = 0.5;
  double RadiusRange[2] = { 0.05, 0.05 };
  int RandomSeed = 1;
  double InitialVelocity[3] = { 0.0, 0.0, 0.0 };
  int CheckpointInterval = 10;
  double CheckpointMemoryLimit = 256.0;
  int MaximumTextureSize = 0;
  int CurrentStep = -1;
  int StepsComputed = 0;

private:
  vtkSDFParticleFilter(const vtkSDFParticleFilter&) = delete;
  void operator=(const vtkSDFParticleFilter&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
