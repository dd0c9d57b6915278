#include "vtkSDFParticleEmitter.h"

#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkSDFNode.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#include <unistd.h>
#endif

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

// Ball memory: 32 bytes, twice over (state and first checkpoint) plus the output.
bool CheckMemory(vtkIdType n, std::string& error)
{
  const double bytes = static_cast<double>(n) * 100.0;
  std::string limit;
  const double available = AvailableMemory(limit);
  if (available > 0.0 && bytes > available)
  {
    const double GiB = 1024.0 * 1024.0 * 1024.0;
    std::ostringstream msg;
    msg << n << " balls need about " << bytes / GiB << " GiB, more than the " << available / GiB
        << " GiB of " << limit << ": simulate fewer (NumberOfParticles)";
    error = msg.str();
    return false;
  }
  return true;
}

// Tries per emitted ball to find a place outside the SDF.
constexpr int EmitTries = 32;

// Puts the balls in Z (Morton) order of their centres within box b. Balls close in memory
// are then close in space, so the SDF evaluation of neighbouring balls takes the same
// branches: the CPU predicts them and the GPU's lanes (llvmpipe's SIMD lanes) agree.
void SortAlongZCurve(State& state, const double b[6])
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
  State sorted = state;
  for (size_t i = 0; i < n; ++i)
  {
    const size_t from = keys[i].second;
    std::copy_n(state.PositionRadius.data() + 4 * from, 4, sorted.PositionRadius.data() + 4 * i);
    std::copy_n(state.VelocitySpare.data() + 4 * from, 4, sorted.VelocitySpare.data() + 4 * i);
  }
  state = std::move(sorted);
}

void SetBall(State& state, vtkIdType i, const double p[3], const double v[3], double r)
{
  float* pr = state.PositionRadius.data() + 4 * i;
  float* vs = state.VelocitySpare.data() + 4 * i;
  for (int c = 0; c < 3; ++c)
  {
    pr[c] = static_cast<float>(p[c]);
    vs[c] = static_cast<float>(v[c]);
  }
  pr[3] = static_cast<float>(r);
  vs[3] = 0.0f;
}
}

//------------------------------------------------------------------------------
bool vtkSDFParticleEmitter::CheckSettings(vtkPointSet* seeds, vtkIdType n, std::string& error) const
{
  std::ostringstream msg;
  const bool emit = !seeds || seeds->GetNumberOfPoints() == 0;
  if (n <= 0)
  {
    msg << "No balls to simulate: "
        << (seeds ? "the seed input has no points and " : "no seed input and ")
        << "NumberOfParticles is " << this->NumberOfParticles;
  }
  else if (!Finite3(this->InitialVelocity))
  {
    msg << "InitialVelocity must be finite";
  }
  else if ((emit || !seeds->GetPointData()->GetArray("Radius")) &&
    (!(this->RadiusRange[0] > 0.0) || !(this->RadiusRange[1] >= this->RadiusRange[0]) ||
      !std::isfinite(this->RadiusRange[1])))
  {
    msg << "RadiusRange must satisfy 0 < min <= max, got [" << this->RadiusRange[0] << ", "
        << this->RadiusRange[1] << "]";
  }
  else if (emit && this->Shape == BOX)
  {
    for (int i = 0; i < 3; ++i)
    {
      if (!std::isfinite(this->Bounds[2 * i]) || !std::isfinite(this->Bounds[2 * i + 1]) ||
        this->Bounds[2 * i] > this->Bounds[2 * i + 1])
      {
        msg << "EmitterBounds must be finite with min <= max on each axis";
        break;
      }
    }
  }
  else if (emit &&
    (!Finite3(this->Center) || !(this->Radius >= 0.0) || !std::isfinite(this->Radius)))
  {
    msg << "The sphere emitter needs a finite EmitterCenter and EmitterRadius >= 0";
  }
  error = msg.str();
  return error.empty() && CheckMemory(n, error);
}

//------------------------------------------------------------------------------
bool vtkSDFParticleEmitter::ReadSeedArrays(
  vtkPointSet* seeds, vtkDataArray*& vel, vtkDataArray*& rad, std::string& error) const
{
  vel = seeds->GetPointData()->GetArray("Velocity");
  rad = seeds->GetPointData()->GetArray("Radius");
  std::ostringstream msg;
  if (vel && vel->GetNumberOfComponents() != 3)
  {
    msg << "The seeds' \"Velocity\" array must have 3 components, it has "
        << vel->GetNumberOfComponents();
  }
  else if (rad && rad->GetNumberOfComponents() != 1)
  {
    msg << "The seeds' \"Radius\" array must have 1 component, it has "
        << rad->GetNumberOfComponents();
  }
  error = msg.str();
  return error.empty();
}

//------------------------------------------------------------------------------
double vtkSDFParticleEmitter::RandomRadius(vtkIdType i) const
{
  const uint64_t seed = static_cast<uint64_t>(static_cast<uint32_t>(this->RandomSeed));
  const double* rr = this->RadiusRange;
  return rr[0] + (rr[1] - rr[0]) * Uniform01(seed, static_cast<uint64_t>(i), 0);
}

//------------------------------------------------------------------------------
void vtkSDFParticleEmitter::PlaceEmitted(
  vtkIdType i, vtkSDFNode* sdf, double invL, double r, double p[3]) const
{
  const uint64_t seed = static_cast<uint64_t>(static_cast<uint32_t>(this->RandomSeed));
  const uint64_t ball = static_cast<uint64_t>(i);
  // Rejection sampling: a place in the region where the ball does not overlap the SDF,
  // else the last one tried (the first sub-step pushes it out).
  for (int attempt = 0; attempt < EmitTries; ++attempt)
  {
    const uint64_t k = 1 + 8 * static_cast<uint64_t>(attempt);
    if (this->Shape == BOX)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double u = Uniform01(seed, ball, k + c);
        p[c] = this->Bounds[2 * c] + (this->Bounds[2 * c + 1] - this->Bounds[2 * c]) * u;
      }
    }
    else
    {
      // Uniform in the ball without a rejection loop: uniform z and angle give a uniform
      // direction, the cube root of a uniform number the radius.
      const double u = Uniform01(seed, ball, k);
      const double z = 2.0 * Uniform01(seed, ball, k + 1) - 1.0;
      const double phi = 2.0 * vtkMath::Pi() * Uniform01(seed, ball, k + 2);
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      const double rho = this->Radius * std::cbrt(u);
      p[0] = this->Center[0] + rho * s * std::cos(phi);
      p[1] = this->Center[1] + rho * s * std::sin(phi);
      p[2] = this->Center[2] + rho * z;
    }
    const glm::vec3 q(static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]));
    if (sdf->Evaluate(q) * invL >= r)
    {
      return;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkSDFParticleEmitter::FillSeeds(
  vtkPointSet* seeds, vtkDataArray* vel, vtkDataArray* rad, State& state, std::string& error) const
{
  const vtkIdType n = seeds->GetNumberOfPoints();
  // The first offending ball of each kind, reported after the loop.
  vtkIdType firstBad[3] = { n, n, n };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    double v[3] = { this->InitialVelocity[0], this->InitialVelocity[1], this->InitialVelocity[2] };
    seeds->GetPoint(i, p);
    if (vel)
    {
      vel->GetTuple(i, v);
    }
    const double r = rad ? rad->GetComponent(i, 0) : this->RandomRadius(i);
    const bool bad[3] = { !Finite3(p), !Finite3(v), !(r > 0.0 && std::isfinite(r)) };
    for (int k = 0; k < 3; ++k)
    {
      if (bad[k] && firstBad[k] == n)
      {
        firstBad[k] = i;
      }
    }
    SetBall(state, i, p, v, r);
  }
  std::ostringstream msg;
  if (firstBad[0] < n)
  {
    double p[3];
    seeds->GetPoint(firstBad[0], p);
    msg << "Seed point " << firstBad[0] << " has a non-finite position (" << p[0] << ", " << p[1]
        << ", " << p[2] << ")";
  }
  else if (firstBad[1] < n)
  {
    msg << "Seed point " << firstBad[1] << " has a non-finite velocity";
  }
  else if (firstBad[2] < n)
  {
    msg << "Seed point " << firstBad[2] << " has radius " << rad->GetComponent(firstBad[2], 0)
        << "; radii must be positive and finite";
  }
  error = msg.str();
  return error.empty();
}

//------------------------------------------------------------------------------
void vtkSDFParticleEmitter::FillEmitted(vtkSDFNode* sdf, State& state) const
{
  const double invL = 1.0 / sdf->GetLipschitz();
  for (vtkIdType i = 0; i < state.GetNumberOfBalls(); ++i)
  {
    double p[3];
    const double r = this->RandomRadius(i);
    this->PlaceEmitted(i, sdf, invL, r, p);
    SetBall(state, i, p, this->InitialVelocity, r);
  }
}

//------------------------------------------------------------------------------
bool vtkSDFParticleEmitter::Build(
  vtkPointSet* seeds, vtkSDFNode* sdf, State& state, std::string& error) const
{
  const vtkIdType nseeds = seeds ? seeds->GetNumberOfPoints() : 0;
  const bool emit = nseeds == 0;
  const vtkIdType n = emit ? this->NumberOfParticles : nseeds;
  if (!this->CheckSettings(seeds, n, error))
  {
    return false;
  }
  state.Resize(n);
  if (emit)
  {
    this->FillEmitted(sdf, state);
  }
  else
  {
    vtkDataArray* vel = nullptr;
    vtkDataArray* rad = nullptr;
    if (!this->ReadSeedArrays(seeds, vel, rad, error) ||
      !this->FillSeeds(seeds, vel, rad, state, error))
    {
      return false;
    }
  }
  // Floats must hold the values too (a finite double may overflow a float).
  for (size_t i = 0; i < state.PositionRadius.size(); ++i)
  {
    if (!std::isfinite(state.PositionRadius[i]) || !std::isfinite(state.VelocitySpare[i]))
    {
      error = "Ball " + std::to_string(i / 4) + " has a value beyond the float range";
      return false;
    }
  }
  if (emit)
  {
    // Emitted balls are numbered along a Z curve through the emitter (seeds keep theirs).
    double b[6];
    for (int c = 0; c < 3; ++c)
    {
      const bool box = this->Shape == BOX;
      b[2 * c] = box ? this->Bounds[2 * c] : this->Center[c] - this->Radius;
      b[2 * c + 1] = box ? this->Bounds[2 * c + 1] : this->Center[c] + this->Radius;
    }
    SortAlongZCurve(state, b);
  }
  return true;
}
