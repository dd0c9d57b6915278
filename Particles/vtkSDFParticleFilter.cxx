#include "vtkSDFParticleFilter.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSDFFieldData.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleCPUSimulator.h"
#include "vtkSDFParticleEmitter.h"
#include "vtkSDFParticleGPUSimulator.h"
#include "vtkSDFSceneIO.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSDFParticleFilter);

using sdftrace::particles::Settings;
using sdftrace::particles::State;

namespace
{
bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The SDF at a step's time: time-dependent parameters follow the simulation when animate.
void SetStepTime(vtkSDFNode* sdf, bool animate, double time)
{
  if (animate)
  {
    sdf->SetTime(time);
  }
  sdf->Update();
}

// Leaves the user's node at its own time whatever the exit.
struct RestoreTime
{
  vtkSDFNode* Node;
  double Time;
  bool Active;
  ~RestoreTime()
  {
    if (this->Active)
    {
      this->Node->SetTime(this->Time);
      this->Node->Update();
    }
  }
};

// One point and one vertex per ball, with "Velocity", "Radius" (the active scalars) and "Id".
// The n balls of state from index first on, numbered from firstId.
void FillOutput(
  const State& state, vtkIdType first, vtkIdType n, vtkIdType firstId, vtkPolyData* output)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(n);
  vtkNew<vtkFloatArray> velocity;
  velocity->SetName("Velocity");
  velocity->SetNumberOfComponents(3);
  velocity->SetNumberOfTuples(n);
  vtkNew<vtkFloatArray> radius;
  radius->SetName("Radius");
  radius->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> ids;
  ids->SetName("Id");
  ids->SetNumberOfTuples(n);
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(n + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(n);
  float* xyz = static_cast<float*>(points->GetVoidPointer(0));
  float* uvw = velocity->GetPointer(0);
  float* rad = radius->GetPointer(0);
  vtkIdType* id = ids->GetPointer(0);
  vtkIdType* off = offsets->GetPointer(0);
  vtkIdType* conn = connectivity->GetPointer(0);
  const float* pr = state.PositionRadius.data() + 4 * first;
  const float* vs = state.VelocitySpare.data() + 4 * first;
  vtkSMPTools::For(0, n,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType i = begin; i < end; ++i)
      {
        for (int c = 0; c < 3; ++c)
        {
          xyz[3 * i + c] = pr[4 * i + c];
          uvw[3 * i + c] = vs[4 * i + c];
        }
        rad[i] = pr[4 * i + 3];
        id[i] = firstId + i;
        off[i] = i;
        conn[i] = i;
      }
    });
  off[n] = n;
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(velocity);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->AddArray(ids);
  output->GetPointData()->SetActiveScalars("Radius");
}
}

//------------------------------------------------------------------------------
struct vtkSDFParticleFilter::Internals
{
  vtkSmartPointer<vtkSDFParticleCPUSimulator> CPU;
  vtkSmartPointer<vtkSDFParticleGPUSimulator> GPU;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSDFParticleSimulator* Loaded = nullptr; // the simulator holding step CurrentStep
  std::map<int, State> Checkpoints;          // step -> state; step 0 is always kept
  State Current; // the state read back for the output, reused: fresh pages fault, slowly
  std::string Signature;
  vtkSmartPointer<vtkSDFNode> InputSDF; // the SDF read from port 0
  std::string InputSDFText;
  int LastRequestedStep = 0;
  std::vector<float> LastPackedValues;      // the SDF of the last step computed
  vtkSDFNode* LastSDF = nullptr;            // (compared, never dereferenced)
  vtkIdType FirstBall = 0;                  // the global index of this piece's first ball
  vtkIdType ShareOffset = 0, ShareSize = 0; // where in the state, how many balls

  /** The piece outInfo asks for (piece, pieces); 0 of 1 without a request. */
  static void RequestedPiece(vtkInformation* outInfo, int& piece, int& pieces);

  /** Keeps this piece's share of the balls of state: a contiguous run of about n / pieces. */
  void KeepShare(State& state, int piece, int pieces, bool trim);

  /** The SDF port 0 carries (nullptr when none); false with an error when it is invalid. */
  bool ReadInputSDF(vtkSDFParticleFilter* self, vtkInformationVector* port, vtkSDFNode*& sdf);

  /** The first bad parameter, in words; empty when all are good. */
  static std::string CheckParameters(vtkSDFParticleFilter* self);

  /** What the simulation depends on; a change restarts it. */
  static std::string MakeSignature(vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf);

  /** The balls of step 0 from the seeds or the emitter; false with an error on bad input. */
  static bool BuildInitialState(
    vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf, State& state);

  /** The engine UseGPU selects, ready for n balls; nullptr with an error. */
  vtkSDFParticleSimulator* ChooseSimulator(vtkSDFParticleFilter* self, vtkIdType n);

  /** The step a request asks for (UPDATE_TIME_STEP / TimeStep, clamped). */
  int RequestedStep(vtkSDFParticleFilter* self, vtkInformation* outInfo);

  /**
   * Brings sim to step target (from the nearest checkpoint when going back), keeping
   * checkpoints on the way, and reads the state into Current. False with an error.
   */
  bool Advance(vtkSDFParticleFilter* self, vtkSDFParticleSimulator* sim, vtkSDFNode* sdf,
    int target, bool animate);

  size_t CheckpointBytes() const
  {
    size_t bytes = 0;
    for (const auto& c : this->Checkpoints)
    {
      bytes += c.second.GetMemorySize();
    }
    return bytes;
  }
};

//------------------------------------------------------------------------------
vtkSDFParticleFilter::vtkSDFParticleFilter()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

//------------------------------------------------------------------------------
vtkSDFParticleFilter::~vtkSDFParticleFilter()
{
  // No read-back of the state on the way out: only the GL objects go.
  if (this->Internal->GPU)
  {
    this->Internal->GPU->ReleaseGraphicsResources();
  }
  this->SetSDF(nullptr);
}

vtkCxxSetObjectMacro(vtkSDFParticleFilter, SDF, vtkSDFNode);

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::SetRenderWindow(vtkRenderWindow* win)
{
  if (win == this->Internal->Window)
  {
    return;
  }
  // The GPU state lives in the old context: keep it on the CPU side and reload it.
  this->ReleaseGraphicsResources();
  this->Internal->Window = win;
  if (this->Internal->GPU)
  {
    this->Internal->GPU->SetRenderWindow(win);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
vtkRenderWindow* vtkSDFParticleFilter::GetRenderWindow()
{
  if (this->Internal->GPU && this->Internal->GPU->GetRenderWindow())
  {
    return this->Internal->GPU->GetRenderWindow();
  }
  return this->Internal->Window;
}

//------------------------------------------------------------------------------
vtkIdType vtkSDFParticleFilter::GetNumberOfBalls()
{
  auto it = this->Internal->Checkpoints.find(0);
  return it == this->Internal->Checkpoints.end() ? 0 : it->second.GetNumberOfBalls();
}

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::Reset()
{
  this->Internal->Checkpoints.clear();
  this->Internal->Signature.clear();
  this->Internal->Loaded = nullptr;
  this->CurrentStep = -1;
  this->StepsComputed = 0;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::ReleaseGraphicsResources()
{
  Internals& in = *this->Internal;
  if (in.GPU)
  {
    if (in.Loaded == in.GPU.Get() && this->CurrentStep >= 0 &&
      !in.Checkpoints.count(this->CurrentStep))
    {
      // Keep the current step: the next request continues from it on a new context.
      State state;
      if (in.GPU->GetState(state))
      {
        in.Checkpoints[this->CurrentStep] = std::move(state);
      }
    }
    in.GPU->ReleaseGraphicsResources();
    if (in.Loaded == in.GPU.Get())
    {
      in.Loaded = nullptr;
    }
  }
}

//------------------------------------------------------------------------------
vtkMTimeType vtkSDFParticleFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->SDF)
  {
    t = std::max(t, this->SDF->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkSDFParticleFilter::FillInputPortInformation(int port, vtkInformation* info)
{
  // Port 0: the data carrying the SDF; port 1: the seed points.
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkDataObject" : "vtkPointSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFParticleFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (!(this->TimeStep > 0.0) || !std::isfinite(this->TimeStep))
  {
    vtkErrorMacro(<< "TimeStep must be a positive number, got " << this->TimeStep);
    return 0;
  }
  if (this->NumberOfTimeSteps < 0)
  {
    vtkErrorMacro(<< "NumberOfTimeSteps must be >= 0, got " << this->NumberOfTimeSteps);
    return 0;
  }
  std::vector<double> times(static_cast<size_t>(this->NumberOfTimeSteps) + 1);
  for (size_t i = 0; i < times.size(); ++i)
  {
    times[i] = static_cast<double>(i) * this->TimeStep;
  }
  outInfo->Set(
    vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(), static_cast<int>(times.size()));
  const double range[2] = { times.front(), times.back() };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  return 1;
}

//------------------------------------------------------------------------------
int vtkSDFParticleFilter::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The seeds and the SDF source give the initial state only: ask them for their first
  // time, not for the simulation's, and for all of their data: every piece builds the
  // whole initial state and simulates its share of it (see KeepShare).
  for (int port = 0; port < 2; ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* info = inputVector[port]->GetInformationObject(i);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      if (info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) &&
        info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) > 0)
      {
        info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(),
          info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[0]);
      }
      else
      {
        info->Remove(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
      }
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::Internals::RequestedPiece(
  vtkInformation* outInfo, int& piece, int& pieces)
{
  piece = 0;
  pieces = 1;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
  {
    pieces = std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
    piece =
      std::min(std::max(0, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())),
        pieces - 1);
  }
}

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::Internals::KeepShare(State& state, int piece, int pieces, bool trim)
{
  // Balls that do not interact: a piece simulates its run of the initial order (the
  // emitter's Z curve: neighbours in space) and gives the same balls, bit for bit, as
  // the whole simulation does. Colliding balls (no trim): it simulates all, outputs its run.
  const vtkIdType n = state.GetNumberOfBalls();
  const vtkIdType first = n * piece / pieces;
  const vtkIdType last = n * (piece + 1) / pieces;
  this->FirstBall = first;
  this->ShareOffset = trim ? 0 : first;
  this->ShareSize = last - first;
  if (pieces == 1 || !trim)
  {
    return;
  }
  for (std::vector<float>* v : { &state.PositionRadius, &state.VelocitySpare })
  {
    v->erase(v->begin() + 4 * last, v->end());
    v->erase(v->begin(), v->begin() + 4 * first);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFParticleFilter::Internals::ReadInputSDF(
  vtkSDFParticleFilter* self, vtkInformationVector* port, vtkSDFNode*& sdf)
{
  sdf = nullptr;
  vtkDataObject* carrier =
    port->GetNumberOfInformationObjects() > 0 ? vtkDataObject::GetData(port, 0) : nullptr;
  const std::string json = vtkSDFFieldData::GetSDFText(carrier);
  if (json.empty())
  {
    return true;
  }
  if (json != this->InputSDFText || !this->InputSDF)
  {
    std::string error;
    vtkSDFNode* node = vtkSDFFieldData::ReadNode(carrier, 0.0, error);
    if (!node)
    {
      vtkErrorWithObjectMacro(self, << "The SDF input (port 0): " << error);
      return false;
    }
    this->InputSDF.TakeReference(node);
    this->InputSDFText = json;
  }
  sdf = this->InputSDF;
  return true;
}

//------------------------------------------------------------------------------
std::string vtkSDFParticleFilter::Internals::CheckParameters(vtkSDFParticleFilter* self)
{
  std::ostringstream bad;
  if (!(self->TimeStep > 0.0) || !std::isfinite(self->TimeStep))
  {
    bad << "TimeStep must be a positive number, got " << self->TimeStep;
  }
  else if (self->SubSteps < 1)
  {
    bad << "SubSteps must be >= 1, got " << self->SubSteps;
  }
  else if (!(self->TimeStep / self->SubSteps >= FLT_MIN) ||
    !(vtkMath::Norm(self->Gravity) * self->TimeStep * self->TimeStep < FLT_MAX / 16.0) ||
    !(self->TimeStep < FLT_MAX / 16.0))
  {
    // The simulation runs in float: a step beyond its range makes every ball inf or NaN,
    // one below it never moves them.
    bad << "TimeStep " << self->TimeStep << " is out of the float range the simulation runs in "
        << "(its sub-steps, and gravity times its square, must be finite floats)";
  }
  else if (self->NumberOfTimeSteps < 0)
  {
    bad << "NumberOfTimeSteps must be >= 0, got " << self->NumberOfTimeSteps;
  }
  else if (!Finite3(self->Gravity))
  {
    bad << "Gravity must be finite";
  }
  else if (!(self->Restitution >= 0.0 && self->Restitution <= 1.0))
  {
    bad << "Restitution must be in [0, 1], got " << self->Restitution;
  }
  else if (!(self->Friction >= 0.0) || !std::isfinite(self->Friction))
  {
    bad << "Friction must be a number >= 0, got " << self->Friction;
  }
  else if (!(self->Damping >= 0.0) || !std::isfinite(self->Damping))
  {
    bad << "Damping must be a number >= 0, got " << self->Damping;
  }
  else if (!std::isfinite(self->SDFTimeOffset))
  {
    bad << "SDFTimeOffset must be finite";
  }
  else if (self->PushOutIterations < 0)
  {
    bad << "PushOutIterations must be >= 0, got " << self->PushOutIterations;
  }
  else if (!(self->BallRestitution >= 0.0 && self->BallRestitution <= 1.0))
  {
    bad << "BallRestitution must be in [0, 1], got " << self->BallRestitution;
  }
  else if (self->BallCollisionIterations < 1)
  {
    bad << "BallCollisionIterations must be >= 1, got " << self->BallCollisionIterations;
  }
  return bad.str();
}

//------------------------------------------------------------------------------
std::string vtkSDFParticleFilter::Internals::MakeSignature(
  vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf)
{
  // The SDF's JSON holds expressions, not the time-dependent values, so only real edits
  // count.
  std::ostringstream sig;
  sig.precision(17);
  sig << self->TimeStep << ' ' << self->SubSteps << ' ' << self->Gravity[0] << ' '
      << self->Gravity[1] << ' ' << self->Gravity[2] << ' ' << self->Restitution << ' '
      << self->Friction << ' ' << self->Damping << ' ' << self->PushOutIterations << ' '
      << self->UseGPU << ' ' << self->AnimateSDF << ' ' << self->SDFTimeOffset << ' '
      << self->NumberOfParticles << ' ' << self->EmitterShape << ' ' << self->BallCollisions << ' '
      << self->BallRestitution << ' ' << self->BallCollisionIterations << ' ';
  for (double b : self->EmitterBounds)
  {
    sig << b << ' ';
  }
  sig << self->EmitterCenter[0] << ' ' << self->EmitterCenter[1] << ' ' << self->EmitterCenter[2]
      << ' ' << self->EmitterRadius << ' ' << self->RadiusRange[0] << ' ' << self->RadiusRange[1]
      << ' ' << self->RandomSeed << ' ' << self->InitialVelocity[0] << ' '
      << self->InitialVelocity[1] << ' ' << self->InitialVelocity[2] << ' ' << seeds << ' '
      << (seeds ? seeds->GetMTime() : 0) << ' ' << sdf << ' ' << sdf->GetStructureKey() << ' '
      << vtkSDFSceneIO::WriteNode(sdf);
  return sig.str();
}

//------------------------------------------------------------------------------
bool vtkSDFParticleFilter::Internals::BuildInitialState(
  vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf, State& state)
{
  vtkSDFParticleEmitter emitter;
  emitter.NumberOfParticles = self->NumberOfParticles;
  emitter.Shape = self->EmitterShape;
  std::copy_n(self->EmitterBounds, 6, emitter.Bounds);
  std::copy_n(self->EmitterCenter, 3, emitter.Center);
  emitter.Radius = self->EmitterRadius;
  std::copy_n(self->RadiusRange, 2, emitter.RadiusRange);
  emitter.RandomSeed = self->RandomSeed;
  std::copy_n(self->InitialVelocity, 3, emitter.InitialVelocity);
  std::string error;
  if (!emitter.Build(seeds, sdf, state, error))
  {
    vtkErrorWithObjectMacro(self, << error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkSDFParticleSimulator* vtkSDFParticleFilter::Internals::ChooseSimulator(
  vtkSDFParticleFilter* self, vtkIdType n)
{
  if (!self->UseGPU)
  {
    if (!this->CPU)
    {
      this->CPU = vtkSmartPointer<vtkSDFParticleCPUSimulator>::New();
    }
    return this->CPU;
  }
  if (!this->GPU)
  {
    this->GPU = vtkSmartPointer<vtkSDFParticleGPUSimulator>::New();
    this->GPU->SetRenderWindow(this->Window);
  }
  this->GPU->SetMaximumTextureSize(self->MaximumTextureSize);
  if (!this->GPU->Initialize())
  {
    vtkErrorWithObjectMacro(self, << this->GPU->GetLastError());
    return nullptr;
  }
  int w = 0;
  int h = 0;
  std::string msg;
  if (!this->GPU->ComputeTextureSize(n, w, h, msg))
  {
    vtkErrorWithObjectMacro(self, << "Too many balls for the GPU path: " << msg);
    return nullptr;
  }
  return this->GPU;
}

//------------------------------------------------------------------------------
int vtkSDFParticleFilter::Internals::RequestedStep(
  vtkSDFParticleFilter* self, vtkInformation* outInfo)
{
  int target = this->LastRequestedStep;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    const double k = std::isfinite(t) ? std::round(t / self->TimeStep) : 0.0;
    target = static_cast<int>(std::min(std::max(k, 0.0), double(self->NumberOfTimeSteps)));
  }
  target = std::min(std::max(target, 0), self->NumberOfTimeSteps);
  this->LastRequestedStep = target;
  return target;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleFilter::Internals::Advance(vtkSDFParticleFilter* self,
  vtkSDFParticleSimulator* sim, vtkSDFNode* sdf, int target, bool animate)
{
  // Backward, or nothing loaded: start from the nearest checkpoint at or before target.
  if (this->Loaded != sim || self->CurrentStep < 0 || target < self->CurrentStep)
  {
    auto it = this->Checkpoints.upper_bound(target);
    --it; // step 0 is always there
    if (!sim->SetState(it->second))
    {
      vtkErrorWithObjectMacro(self, << sim->GetLastError());
      this->Loaded = nullptr;
      return false;
    }
    this->Loaded = sim;
    self->CurrentStep = it->first;
  }

  Settings settings;
  for (int i = 0; i < 3; ++i)
  {
    settings.Gravity[i] = static_cast<float>(self->Gravity[i]);
  }
  settings.SubSteps = self->SubSteps;
  settings.SubStepLength = static_cast<float>(self->TimeStep / self->SubSteps);
  settings.Restitution = static_cast<float>(self->Restitution);
  settings.Friction = static_cast<float>(self->Friction);
  settings.Damping = static_cast<float>(self->Damping);
  settings.PushOutIterations = self->PushOutIterations;
  settings.BallCollisions = self->BallCollisions;
  settings.BallRestitution = static_cast<float>(self->BallRestitution);
  settings.BallCollisionIterations = self->BallCollisionIterations;

  const double limit = self->CheckpointMemoryLimit * 1024.0 * 1024.0;
  bool haveCurrent = false;
  std::vector<float> packed;
  while (self->CurrentStep < target)
  {
    // The SDF at the step's end: the output of step k rests on the SDF drawn at its time.
    SetStepTime(sdf, animate, self->SDFTimeOffset + (self->CurrentStep + 1.0) * self->TimeStep);
    // A moved or edited SDF voids the clearance bounds the balls carry between steps.
    packed.clear();
    sdf->AppendPackedValues(packed);
    settings.SDFChanged = packed != this->LastPackedValues || sdf != this->LastSDF;
    this->LastPackedValues = packed;
    this->LastSDF = sdf;
    if (!sim->Step(sdf, settings))
    {
      vtkErrorWithObjectMacro(
        self, << "Step " << self->CurrentStep << " failed: " << sim->GetLastError());
      this->Loaded = nullptr;
      return false;
    }
    ++self->CurrentStep;
    ++self->StepsComputed;
    haveCurrent = false;
    if (self->CheckpointInterval > 0 && self->CurrentStep % self->CheckpointInterval == 0 &&
      !this->Checkpoints.count(self->CurrentStep) &&
      static_cast<double>(this->CheckpointBytes() + this->Checkpoints[0].GetMemorySize()) <= limit)
    {
      if (!sim->GetState(this->Current))
      {
        vtkErrorWithObjectMacro(self, << sim->GetLastError());
        this->Loaded = nullptr;
        return false;
      }
      haveCurrent = true;
      this->Checkpoints[self->CurrentStep] = this->Current;
    }
  }
  if (!haveCurrent && !sim->GetState(this->Current))
  {
    vtkErrorWithObjectMacro(self, << sim->GetLastError());
    this->Loaded = nullptr;
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkSDFParticleFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  vtkPointSet* seeds = vtkPointSet::GetData(inputVector[1], 0);
  int piece = 0;
  int pieces = 1;
  Internals::RequestedPiece(outInfo, piece, pieces);

  // The SDF: SetSDF, else the one port 0 carries.
  vtkSDFNode* sdf = this->SDF;
  if (!sdf && !in.ReadInputSDF(this, inputVector[0], sdf))
  {
    return 0;
  }
  if (!sdf)
  {
    vtkErrorMacro(<< "No SDF: call SetSDF() or connect a source whose output carries the "
                     "scene as the field-data string \"SDF\" to port 0");
    return 0;
  }
  std::string msg;
  if (!sdf->Validate(msg))
  {
    vtkErrorMacro(<< "Invalid SDF: " << msg);
    return 0;
  }
  const std::string bad = Internals::CheckParameters(this);
  if (!bad.empty())
  {
    vtkErrorMacro(<< bad);
    return 0;
  }

  // Restart when anything the simulation depends on changed.
  const std::string signature = Internals::MakeSignature(this, seeds, sdf) + " piece " +
    std::to_string(piece) + "/" + std::to_string(pieces);
  if (signature != in.Signature)
  {
    in.Checkpoints.clear();
    in.Loaded = nullptr;
    this->CurrentStep = -1;
    this->StepsComputed = 0;
    in.Signature.clear();
  }

  const bool animate = this->AnimateSDF && sdf->IsTimeDependent();
  const RestoreTime restore{ sdf, sdf->GetTime(), animate };
  if (!in.Checkpoints.count(0))
  {
    SetStepTime(sdf, animate, this->SDFTimeOffset);
    State initial;
    if (!Internals::BuildInitialState(this, seeds, sdf, initial))
    {
      return 0;
    }
    in.KeepShare(initial, piece, pieces, !this->BallCollisions);
    in.Checkpoints[0] = std::move(initial);
    in.Signature = signature;
    this->CurrentStep = 0;
    in.Loaded = nullptr;
  }

  if (pieces > 1 && in.ShareSize == 0)
  {
    output->Initialize(); // more pieces than balls
    output->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), 0.0);
    return 1;
  }
  vtkSDFParticleSimulator* sim = in.ChooseSimulator(this, in.Checkpoints[0].GetNumberOfBalls());
  if (!sim || !in.Advance(this, sim, sdf, in.RequestedStep(this, outInfo), animate))
  {
    return 0;
  }
  FillOutput(in.Current, in.ShareOffset, in.ShareSize, in.FirstBall, output);
  output->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), static_cast<double>(this->CurrentStep) * this->TimeStep);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSDFParticleFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SDF: " << this->SDF << "\n";
  os << indent << "NumberOfTimeSteps: " << this->NumberOfTimeSteps << "\n";
  os << indent << "TimeStep: " << this->TimeStep << "\n";
  os << indent << "SubSteps: " << this->SubSteps << "\n";
  os << indent << "Gravity: " << this->Gravity[0] << " " << this->Gravity[1] << " "
     << this->Gravity[2] << "\n";
  os << indent << "Restitution: " << this->Restitution << "\n";
  os << indent << "Friction: " << this->Friction << "\n";
  os << indent << "Damping: " << this->Damping << "\n";
  os << indent << "PushOutIterations: " << this->PushOutIterations << "\n";
  os << indent << "BallCollisions: " << this->BallCollisions << " (restitution "
     << this->BallRestitution << ", " << this->BallCollisionIterations << " passes)\n";
  os << indent << "UseGPU: " << this->UseGPU << "\n";
  os << indent << "AnimateSDF: " << this->AnimateSDF << "\n";
  os << indent << "SDFTimeOffset: " << this->SDFTimeOffset << "\n";
  os << indent << "NumberOfParticles: " << this->NumberOfParticles << "\n";
  os << indent << "EmitterShape: " << (this->EmitterShape == EMITTER_BOX ? "box" : "sphere")
     << "\n";
  os << indent << "EmitterBounds: " << this->EmitterBounds[0] << " " << this->EmitterBounds[1]
     << " " << this->EmitterBounds[2] << " " << this->EmitterBounds[3] << " "
     << this->EmitterBounds[4] << " " << this->EmitterBounds[5] << "\n";
  os << indent << "EmitterCenter: " << this->EmitterCenter[0] << " " << this->EmitterCenter[1]
     << " " << this->EmitterCenter[2] << "\n";
  os << indent << "EmitterRadius: " << this->EmitterRadius << "\n";
  os << indent << "RadiusRange: " << this->RadiusRange[0] << " " << this->RadiusRange[1] << "\n";
  os << indent << "RandomSeed: " << this->RandomSeed << "\n";
  os << indent << "InitialVelocity: " << this->InitialVelocity[0] << " " << this->InitialVelocity[1]
     << " " << this->InitialVelocity[2] << "\n";
  os << indent << "CheckpointInterval: " << this->CheckpointInterval << "\n";
  os << indent << "CheckpointMemoryLimit: " << this->CheckpointMemoryLimit << " MiB\n";
  os << indent << "MaximumTextureSize: " << this->MaximumTextureSize << "\n";
  os << indent << "CurrentStep: " << this->CurrentStep << "\n";
  os << indent << "StepsComputed: " << this->StepsComputed << "\n";
  os << indent << "Checkpoints: " << this->Internal->Checkpoints.size() << "\n";
}
