#include "vtkSDFParticleFilter.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLogger.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkSDFNode.h"
#include "vtkSDFParticleCPUSimulator.h"
#include "vtkSDFParticleGPUSimulator.h"
#include "vtkSDFSceneIO.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

vtkStandardNewMacro(vtkSDFParticleFilter);

using sdftrace::particles::Settings;
using sdftrace::particles::State;

namespace
{
// Counter-based random numbers (SplitMix64): ball i's values depend on the seed and i
// only, so emission is the same on any number of threads and on any platform.
uint64_t Mix(uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double Uniform01(uint64_t seed, uint64_t ball, uint64_t k)
{
  const uint64_t x = Mix(Mix(seed ^ (ball * 0xD1B54A32D192ED03ull)) + k);
  return static_cast<double>(x >> 11) * (1.0 / 9007199254740992.0);
}

bool Finite3(const double v[3])
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The memory the balls may take, in bytes: MemAvailable, and no more than an
// address-space limit (ulimit -v) leaves beyond what the process maps; `what` names the
// binding one. Zero when neither is known. Checked before allocating, so that too many
// balls are refused with a message instead of std::bad_alloc.
double AvailableMemory(std::string& what)
{
  double available = 0.0;
#if defined(__linux__)
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  while (meminfo >> key >> kib)
  {
    if (key == "MemAvailable:")
    {
      available = kib * 1024.0;
      what = "available physical memory";
      break;
    }
    meminfo.ignore(256, '\n');
  }
  struct rlimit as;
  if (getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
  {
    std::ifstream statm("/proc/self/statm");
    double pages = 0.0;
    statm >> pages;
    const double left =
      std::max(0.0, static_cast<double>(as.rlim_cur) - pages * sysconf(_SC_PAGESIZE));
    if (!(available > 0.0) || left < available)
    {
      available = left;
      what = "memory left under the address-space limit (ulimit -v)";
    }
  }
#else
  (void)what;
#endif
  return available;
}

// Tries per emitted ball to find a place outside the SDF.
constexpr int EmitTries = 32;

// Puts the balls in Z (Morton) order of their centres within box b. Balls close in memory
// are then close in space, so the SDF evaluation of neighbouring balls takes the same
// branches: the CPU predicts them and the GPU's lanes (llvmpipe's SIMD lanes) agree.
void SortAlongZCurve(sdftrace::particles::State& state, const double b[6])
{
  const size_t n = state.PositionRadius.size() / 4;
  const double lo[3] = { b[0], b[2], b[4] };
  const double hi[3] = { b[1], b[3], b[5] };
  std::vector<std::pair<uint32_t, uint32_t>> keys(n);
  for (size_t i = 0; i < n; ++i)
  {
    keys[i] = { sdftrace::particles::MortonCode(state.PositionRadius.data() + 4 * i, lo, hi),
      static_cast<uint32_t>(i) };
  }
  std::sort(keys.begin(), keys.end());
  sdftrace::particles::State sorted = state;
  for (size_t i = 0; i < n; ++i)
  {
    const size_t from = keys[i].second;
    std::copy_n(state.PositionRadius.data() + 4 * from, 4, sorted.PositionRadius.data() + 4 * i);
    std::copy_n(state.VelocitySpare.data() + 4 * from, 4, sorted.VelocitySpare.data() + 4 * i);
  }
  state = std::move(sorted);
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
  vtkSmartPointer<vtkSDFNode> InputSDF; // the SDF read from port 1
  std::string InputSDFText;
  int LastRequestedStep = 0;
  std::vector<float> LastPackedValues; // the SDF of the last step computed
  vtkSDFNode* LastSDF = nullptr;       // (compared, never dereferenced)
  bool ReportedEmptyPiece = false;     // the log line of pieces > 0 is written once

  /** Balls from the seeds or the emitter, checked; false with an error on bad input. */
  static bool BuildInitialState(
    vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf, State& state);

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
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  }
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
  // time, not for the simulation's, and for all of their data: piece 0 runs the whole
  // simulation (see RequestData).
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
int vtkSDFParticleFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkPolyData* output = vtkPolyData::GetData(outInfo);
  vtkPointSet* seeds = vtkPointSet::GetData(inputVector[0], 0);

  // Balls are not split across pieces (MPI ranks): piece 0 simulates all of them and
  // the other pieces are empty, so the gathered output is the one-piece output.
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    output->Initialize();
    if (!in.ReportedEmptyPiece)
    {
      vtkLog(INFO,
        "vtkSDFParticleFilter: piece "
          << outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER())
          << " is empty; all balls are simulated on piece 0 (rank 0)");
      in.ReportedEmptyPiece = true;
    }
    return 1;
  }

  // The SDF: SetSDF, else the JSON carried by port 1.
  vtkSDFNode* sdf = this->SDF;
  if (!sdf && inputVector[1]->GetNumberOfInformationObjects() > 0)
  {
    vtkDataObject* carrier = vtkDataObject::GetData(inputVector[1], 0);
    auto* text = carrier && carrier->GetFieldData()
      ? vtkStringArray::SafeDownCast(carrier->GetFieldData()->GetAbstractArray("SDF"))
      : nullptr;
    if (text && text->GetNumberOfValues() > 0)
    {
      const std::string& json = text->GetValue(0);
      if (json != in.InputSDFText || !in.InputSDF)
      {
        std::string error;
        vtkSDFNode* node =
          vtkSDFSceneIO::ReadNode(json, error, std::string(), 0.0, carrier->GetFieldData());
        if (!node)
        {
          vtkErrorMacro(<< "The SDF input's \"SDF\" field is not a valid scene: " << error);
          return 0;
        }
        in.InputSDF.TakeReference(node);
        in.InputSDFText = json;
      }
      sdf = in.InputSDF;
    }
  }
  if (!sdf)
  {
    vtkErrorMacro(<< "No SDF: call SetSDF() or connect a source whose output carries the "
                     "scene as the field-data string \"SDF\" to port 1");
    return 0;
  }
  std::string msg;
  if (!sdf->Validate(msg))
  {
    vtkErrorMacro(<< "Invalid SDF: " << msg);
    return 0;
  }

  // Parameters.
  std::ostringstream bad;
  if (!(this->TimeStep > 0.0) || !std::isfinite(this->TimeStep))
  {
    bad << "TimeStep must be a positive number, got " << this->TimeStep;
  }
  else if (this->SubSteps < 1)
  {
    bad << "SubSteps must be >= 1, got " << this->SubSteps;
  }
  else if (!(this->TimeStep / this->SubSteps >= FLT_MIN) ||
    !(vtkMath::Norm(this->Gravity) * this->TimeStep * this->TimeStep < FLT_MAX / 16.0) ||
    !(this->TimeStep < FLT_MAX / 16.0))
  {
    // The simulation runs in float: a step beyond its range makes every ball inf or NaN,
    // one below it never moves them.
    bad << "TimeStep " << this->TimeStep << " is out of the float range the simulation runs in "
        << "(its sub-steps, and gravity times its square, must be finite floats)";
  }
  else if (this->NumberOfTimeSteps < 0)
  {
    bad << "NumberOfTimeSteps must be >= 0, got " << this->NumberOfTimeSteps;
  }
  else if (!Finite3(this->Gravity))
  {
    bad << "Gravity must be finite";
  }
  else if (!(this->Restitution >= 0.0 && this->Restitution <= 1.0))
  {
    bad << "Restitution must be in [0, 1], got " << this->Restitution;
  }
  else if (!(this->Friction >= 0.0) || !std::isfinite(this->Friction))
  {
    bad << "Friction must be a number >= 0, got " << this->Friction;
  }
  else if (!(this->Damping >= 0.0) || !std::isfinite(this->Damping))
  {
    bad << "Damping must be a number >= 0, got " << this->Damping;
  }
  else if (!std::isfinite(this->SDFTimeOffset))
  {
    bad << "SDFTimeOffset must be finite";
  }
  else if (this->PushOutIterations < 0)
  {
    bad << "PushOutIterations must be >= 0, got " << this->PushOutIterations;
  }
  if (!bad.str().empty())
  {
    vtkErrorMacro(<< bad.str());
    return 0;
  }

  // Restart when anything the simulation depends on changed: parameters, seeds, the
  // SDF (its JSON holds expressions, not the time-dependent values, so only real edits
  // count) and the path.
  std::ostringstream sig;
  sig.precision(17);
  sig << this->TimeStep << ' ' << this->SubSteps << ' ' << this->Gravity[0] << ' '
      << this->Gravity[1] << ' ' << this->Gravity[2] << ' ' << this->Restitution << ' '
      << this->Friction << ' ' << this->Damping << ' ' << this->PushOutIterations << ' '
      << this->UseGPU << ' ' << this->AnimateSDF << ' ' << this->SDFTimeOffset << ' '
      << this->NumberOfParticles << ' ' << this->EmitterShape << ' ';
  for (double b : this->EmitterBounds)
  {
    sig << b << ' ';
  }
  sig << this->EmitterCenter[0] << ' ' << this->EmitterCenter[1] << ' ' << this->EmitterCenter[2]
      << ' ' << this->EmitterRadius << ' ' << this->RadiusRange[0] << ' ' << this->RadiusRange[1]
      << ' ' << this->RandomSeed << ' ' << this->InitialVelocity[0] << ' '
      << this->InitialVelocity[1] << ' ' << this->InitialVelocity[2] << ' ' << seeds << ' '
      << (seeds ? seeds->GetMTime() : 0) << ' ' << sdf << ' ' << sdf->GetStructureKey() << ' '
      << vtkSDFSceneIO::WriteNode(sdf);
  if (sig.str() != in.Signature)
  {
    in.Checkpoints.clear();
    in.Loaded = nullptr;
    this->CurrentStep = -1;
    this->StepsComputed = 0;
    in.Signature.clear();
  }

  const double savedTime = sdf->GetTime();
  const bool animate = this->AnimateSDF && sdf->IsTimeDependent();
  auto setTime = [&](int step)
  {
    if (animate)
    {
      sdf->SetTime(this->SDFTimeOffset + static_cast<double>(step) * this->TimeStep);
    }
    sdf->Update();
  };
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
  } restore{ sdf, savedTime, animate };

  if (!in.Checkpoints.count(0))
  {
    setTime(0);
    State initial;
    if (!Internals::BuildInitialState(this, seeds, sdf, initial))
    {
      return 0;
    }
    in.Checkpoints[0] = std::move(initial);
    in.Signature = sig.str();
    this->CurrentStep = 0;
    in.Loaded = nullptr;
  }
  const vtkIdType n = in.Checkpoints[0].GetNumberOfBalls();

  // The path.
  vtkSDFParticleSimulator* sim = nullptr;
  if (this->UseGPU)
  {
    if (!in.GPU)
    {
      in.GPU = vtkSmartPointer<vtkSDFParticleGPUSimulator>::New();
      in.GPU->SetRenderWindow(in.Window);
    }
    in.GPU->SetMaximumTextureSize(this->MaximumTextureSize);
    if (!in.GPU->Initialize())
    {
      vtkErrorMacro(<< in.GPU->GetLastError());
      return 0;
    }
    int w = 0;
    int h = 0;
    if (!in.GPU->ComputeTextureSize(n, w, h, msg))
    {
      vtkErrorMacro(<< "Too many balls for the GPU path: " << msg);
      return 0;
    }
    sim = in.GPU;
  }
  else
  {
    if (!in.CPU)
    {
      in.CPU = vtkSmartPointer<vtkSDFParticleCPUSimulator>::New();
    }
    sim = in.CPU;
  }

  // The requested step.
  int target = in.LastRequestedStep;
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    const double t = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
    const double k = std::isfinite(t) ? std::round(t / this->TimeStep) : 0.0;
    target = static_cast<int>(std::min(std::max(k, 0.0), double(this->NumberOfTimeSteps)));
  }
  target = std::min(std::max(target, 0), this->NumberOfTimeSteps);
  in.LastRequestedStep = target;

  // Backward, or nothing loaded: start from the nearest checkpoint at or before target.
  if (in.Loaded != sim || this->CurrentStep < 0 || target < this->CurrentStep)
  {
    auto it = in.Checkpoints.upper_bound(target);
    --it; // step 0 is always there
    if (!sim->SetState(it->second))
    {
      vtkErrorMacro(<< sim->GetLastError());
      in.Loaded = nullptr;
      return 0;
    }
    in.Loaded = sim;
    this->CurrentStep = it->first;
  }

  Settings settings;
  for (int i = 0; i < 3; ++i)
  {
    settings.Gravity[i] = static_cast<float>(this->Gravity[i]);
  }
  settings.SubSteps = this->SubSteps;
  settings.SubStepLength = static_cast<float>(this->TimeStep / this->SubSteps);
  settings.Restitution = static_cast<float>(this->Restitution);
  settings.Friction = static_cast<float>(this->Friction);
  settings.Damping = static_cast<float>(this->Damping);
  settings.PushOutIterations = this->PushOutIterations;

  const double limit = this->CheckpointMemoryLimit * 1024.0 * 1024.0;
  State& current = in.Current;
  bool haveCurrent = false;
  std::vector<float> packed;
  while (this->CurrentStep < target)
  {
    // The SDF at the step's end: the output of step k rests on the SDF drawn at its time.
    setTime(this->CurrentStep + 1);
    // A moved or edited SDF voids the clearance bounds the balls carry between steps.
    packed.clear();
    sdf->AppendPackedValues(packed);
    settings.SDFChanged = packed != in.LastPackedValues || sdf != in.LastSDF;
    in.LastPackedValues = packed;
    in.LastSDF = sdf;
    if (!sim->Step(sdf, settings))
    {
      vtkErrorMacro(<< "Step " << this->CurrentStep << " failed: " << sim->GetLastError());
      in.Loaded = nullptr;
      return 0;
    }
    ++this->CurrentStep;
    ++this->StepsComputed;
    haveCurrent = false;
    if (this->CheckpointInterval > 0 && this->CurrentStep % this->CheckpointInterval == 0 &&
      !in.Checkpoints.count(this->CurrentStep) &&
      static_cast<double>(in.CheckpointBytes() + in.Checkpoints[0].GetMemorySize()) <= limit)
    {
      if (!sim->GetState(current))
      {
        vtkErrorMacro(<< sim->GetLastError());
        in.Loaded = nullptr;
        return 0;
      }
      haveCurrent = true;
      in.Checkpoints[this->CurrentStep] = current;
    }
  }
  if (!haveCurrent && !sim->GetState(current))
  {
    vtkErrorMacro(<< sim->GetLastError());
    in.Loaded = nullptr;
    return 0;
  }

  // Output.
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
  const float* pr = current.PositionRadius.data();
  const float* vs = current.VelocitySpare.data();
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
        id[i] = i;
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
  output->GetInformation()->Set(
    vtkDataObject::DATA_TIME_STEP(), static_cast<double>(this->CurrentStep) * this->TimeStep);
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSDFParticleFilter::Internals::BuildInitialState(
  vtkSDFParticleFilter* self, vtkPointSet* seeds, vtkSDFNode* sdf, State& state)
{
  const vtkIdType nseeds = seeds ? seeds->GetNumberOfPoints() : 0;
  const bool emit = nseeds == 0;
  const vtkIdType n = emit ? self->NumberOfParticles : nseeds;
  if (n <= 0)
  {
    vtkErrorWithObjectMacro(
      self, << "No balls to simulate: "
            << (seeds ? "the seed input has no points and " : "no seed input and ")
            << "NumberOfParticles is " << self->NumberOfParticles);
    return false;
  }
  if (!Finite3(self->InitialVelocity))
  {
    vtkErrorWithObjectMacro(self, << "InitialVelocity must be finite");
    return false;
  }
  const bool needRadii = emit || !seeds->GetPointData()->GetArray("Radius");
  if (needRadii &&
    (!(self->RadiusRange[0] > 0.0) || !(self->RadiusRange[1] >= self->RadiusRange[0]) ||
      !std::isfinite(self->RadiusRange[1])))
  {
    vtkErrorWithObjectMacro(self, << "RadiusRange must satisfy 0 < min <= max, got ["
                                  << self->RadiusRange[0] << ", " << self->RadiusRange[1] << "]");
    return false;
  }
  if (emit)
  {
    if (self->EmitterShape == EMITTER_BOX)
    {
      for (int i = 0; i < 3; ++i)
      {
        if (!std::isfinite(self->EmitterBounds[2 * i]) ||
          !std::isfinite(self->EmitterBounds[2 * i + 1]) ||
          self->EmitterBounds[2 * i] > self->EmitterBounds[2 * i + 1])
        {
          vtkErrorWithObjectMacro(
            self, << "EmitterBounds must be finite with min <= max on each axis");
          return false;
        }
      }
    }
    else if (!Finite3(self->EmitterCenter) || !(self->EmitterRadius >= 0.0) ||
      !std::isfinite(self->EmitterRadius))
    {
      vtkErrorWithObjectMacro(
        self, << "The sphere emitter needs a finite EmitterCenter and EmitterRadius >= 0");
      return false;
    }
  }
  // Ball memory: 32 bytes, twice over (state and first checkpoint) plus the output.
  const double bytes = static_cast<double>(n) * 100.0;
  std::string limit;
  const double available = AvailableMemory(limit);
  if (available > 0.0 && bytes > available)
  {
    const double GiB = 1024.0 * 1024.0 * 1024.0;
    vtkErrorWithObjectMacro(self, << n << " balls need about " << bytes / GiB
                                  << " GiB, more than the " << available / GiB << " GiB of "
                                  << limit << ": simulate fewer (NumberOfParticles)");
    return false;
  }

  state.Resize(n);
  vtkDataArray* vel = nullptr;
  vtkDataArray* rad = nullptr;
  if (!emit)
  {
    vel = seeds->GetPointData()->GetArray("Velocity");
    rad = seeds->GetPointData()->GetArray("Radius");
    if (vel && vel->GetNumberOfComponents() != 3)
    {
      vtkErrorWithObjectMacro(
        self, << "The seeds' \"Velocity\" array must have 3 components, it has "
              << vel->GetNumberOfComponents());
      return false;
    }
    if (rad && rad->GetNumberOfComponents() != 1)
    {
      vtkErrorWithObjectMacro(self, << "The seeds' \"Radius\" array must have 1 component, it has "
                                    << rad->GetNumberOfComponents());
      return false;
    }
  }

  const uint64_t seed = static_cast<uint64_t>(static_cast<uint32_t>(self->RandomSeed));
  const double invL = 1.0 / sdf->GetLipschitz();
  const double* rr = self->RadiusRange;
  float* pr = state.PositionRadius.data();
  float* vs = state.VelocitySpare.data();
  // The first offending ball, reported after the loop (threads do not report).
  std::vector<vtkIdType> firstBad(3, n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    double v[3] = { self->InitialVelocity[0], self->InitialVelocity[1], self->InitialVelocity[2] };
    double r = rr[0] + (rr[1] - rr[0]) * Uniform01(seed, static_cast<uint64_t>(i), 0);
    if (!emit)
    {
      seeds->GetPoint(i, p);
      if (vel)
      {
        vel->GetTuple(i, v);
      }
      if (rad)
      {
        r = rad->GetComponent(i, 0);
      }
      if (!Finite3(p) && firstBad[0] == n)
      {
        firstBad[0] = i;
      }
      if (!Finite3(v) && firstBad[1] == n)
      {
        firstBad[1] = i;
      }
      if (!(r > 0.0 && std::isfinite(r)) && firstBad[2] == n)
      {
        firstBad[2] = i;
      }
    }
    else
    {
      // Rejection sampling: a place in the region where the ball does not overlap the
      // SDF, else the last one tried (the first sub-step pushes it out).
      for (int attempt = 0; attempt < EmitTries; ++attempt)
      {
        const uint64_t k = 1 + 8 * static_cast<uint64_t>(attempt);
        if (self->EmitterShape == EMITTER_BOX)
        {
          for (int c = 0; c < 3; ++c)
          {
            const double u = Uniform01(seed, static_cast<uint64_t>(i), k + c);
            p[c] = self->EmitterBounds[2 * c] +
              (self->EmitterBounds[2 * c + 1] - self->EmitterBounds[2 * c]) * u;
          }
        }
        else
        {
          // Uniform in the ball without a rejection loop: uniform z and angle give a
          // uniform direction, the cube root of a uniform number the radius.
          const double u = Uniform01(seed, static_cast<uint64_t>(i), k);
          const double z = 2.0 * Uniform01(seed, static_cast<uint64_t>(i), k + 1) - 1.0;
          const double phi = 2.0 * vtkMath::Pi() * Uniform01(seed, static_cast<uint64_t>(i), k + 2);
          const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
          const double rho = self->EmitterRadius * std::cbrt(u);
          p[0] = self->EmitterCenter[0] + rho * s * std::cos(phi);
          p[1] = self->EmitterCenter[1] + rho * s * std::sin(phi);
          p[2] = self->EmitterCenter[2] + rho * z;
        }
        const glm::vec3 q(
          static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
        if (sdf->Evaluate(q) * invL >= r)
        {
          break;
        }
      }
    }
    for (int c = 0; c < 3; ++c)
    {
      pr[4 * i + c] = static_cast<float>(p[c]);
      vs[4 * i + c] = static_cast<float>(v[c]);
    }
    pr[4 * i + 3] = static_cast<float>(r);
    vs[4 * i + 3] = 0.0f;
  }
  if (firstBad[0] < n)
  {
    double p[3];
    seeds->GetPoint(firstBad[0], p);
    vtkErrorWithObjectMacro(self, << "Seed point " << firstBad[0] << " has a non-finite position ("
                                  << p[0] << ", " << p[1] << ", " << p[2] << ")");
    return false;
  }
  if (firstBad[1] < n)
  {
    vtkErrorWithObjectMacro(self, << "Seed point " << firstBad[1] << " has a non-finite velocity");
    return false;
  }
  if (firstBad[2] < n)
  {
    vtkErrorWithObjectMacro(self, << "Seed point " << firstBad[2] << " has radius "
                                  << rad->GetComponent(firstBad[2], 0)
                                  << "; radii must be positive and finite");
    return false;
  }
  // Floats must hold the values too (a finite double may overflow a float).
  for (size_t i = 0; i < state.PositionRadius.size(); ++i)
  {
    if (!std::isfinite(state.PositionRadius[i]) || !std::isfinite(state.VelocitySpare[i]))
    {
      vtkErrorWithObjectMacro(self, << "Ball " << i / 4 << " has a value beyond the float range");
      return false;
    }
  }
  if (emit)
  {
    // Emitted balls are numbered along a Z curve through the emitter (seeds keep theirs).
    double b[6];
    for (int c = 0; c < 3; ++c)
    {
      const bool box = self->EmitterShape == EMITTER_BOX;
      b[2 * c] = box ? self->EmitterBounds[2 * c] : self->EmitterCenter[c] - self->EmitterRadius;
      b[2 * c + 1] =
        box ? self->EmitterBounds[2 * c + 1] : self->EmitterCenter[c] + self->EmitterRadius;
    }
    SortAlongZCurve(state, b);
  }
  return true;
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
