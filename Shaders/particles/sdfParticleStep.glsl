// sdfParticleStep.glsl -- SDFTrace ball dynamics against an SDF: one time step of one ball
// (gravity, collision detection and response).
//
// One source, two compilers: included by the GPU pass (sdfParticlePassFS.glsl, one ball per
// fragment) and, inside a namespace with `using namespace glm;`, by the CPU reference
// (vtkSDFParticleCPUSimulator). Keep to the common subset: float literals with `f`, no
// swizzles, no out/inout parameters (helpers return structs), declarations before use.
//
// Requires: `float sdfMap(vec3 p)`, the scene's distance (or distance bound), declared
// before this file: the GPU side gets it from vtkSDFGLSLWriter, the CPU side calls the
// node's Evaluate().
// Inputs: an SDFParticle (centre, radius, velocity, clearance bound) and
// SDFParticleParameters.
// Output: sdfParticleStep() returns the ball after Parameters.SubSteps sub-steps;
// sdfParticleFreeStep() the same for a ball that touches nothing, without tracing.
//
// Each sub-step of length h:
//  0. damping; a ball whose cached clearance bound (Spare) exceeds its motion just moves,
//     without evaluating the SDF (conservative advancement; the result is the same);
//  1. push-out of a ball that overlaps the surface (a seed, a moving SDF);
//  2. a ball touching the surface at the start (d - r < skin) gets a contact response;
//  3. the ball moves along its parabola for the rest of the sub-step; the chord from the
//     old to the new centre is sphere traced (steps of (d - r) / L, never less than
//     half a radius, so a thin wall cannot be crossed), and at a contact the velocity is
//     reflected about the SDF normal with restitution and Coulomb friction and the
//     remaining time continues from there (up to SDF_PARTICLE_SEGMENTS pieces);
//  4. push-out along the normal, PushOutIterations times (one per face of a concave
//     corner).
// Normals are tetrahedral differences of sdfMap, taken a little ahead of the ball along its
// motion, so that in a concave corner the face it moves into answers, not a blend.
// Resting contact: when gravity presses the ball into the surface and the rebound would
// not outlast one sub-step, the normal velocity and acceleration are removed and the
// support force feeds Coulomb friction, so a ball at rest stays exactly at rest.

struct SDFParticle
{
  vec3 Position;
  float Radius;   // <= 0 marks an unused texel: the ball is returned unchanged
  vec3 Velocity;
  float Spare;    // a lower bound of (distance - radius) at the centre, 0 when unknown
};

struct SDFParticleParameters
{
  vec3 Gravity;
  float TimeStep;        // length of one sub-step
  float Restitution;     // normal velocity kept by a bounce, in [0, 1]
  float Friction;        // Coulomb coefficient: tangential change <= Friction * normal change
  float Damping;         // linear drag rate (1/s)
  float InvLipschitz;    // 1 / Lipschitz constant of sdfMap: sdfMap * InvLipschitz <= distance
  int PushOutIterations;
  int SubSteps;
  int SDFChanged;        // 1: the SDF changed since the last step, the bounds in Spare are void
};

// Velocity and acceleration after a contact response.
struct SDFParticleContact
{
  vec3 Velocity;
  vec3 Acceleration;
};

// Pieces of motion per sub-step (bounces within one sub-step) and sphere-tracing steps
// per piece.
const int SDF_PARTICLE_SEGMENTS = 6;
const int SDF_PARTICLE_MARCH_STEPS = 48;

// Distance bound of the scene (1-Lipschitz): the sphere-tracing steps are safe.
float sdfParticleDistance(vec3 p, float invLipschitz)
{
  return sdfMap(p) * invLipschitz;
}

// The gradient of sdfMap at p times 2 e, from the four corners p + e c_i of a
// tetrahedron, c_i = (1, -1, -1), (-1, -1, 1), (-1, 1, -1), (1, 1, 1): sum(f_i c_i) is
// 4 e times the gradient. Central differences would take six samples, and normals are a
// large share of the evaluations of a ball in contact; four suffice: exact for a linear
// field, off by e times the Hessian's off-diagonal terms otherwise (under half a degree
// for e = 0.1 r on the default scene's curvatures). An includer that evaluates the four
// points faster together (the CPU reference, as one batch) defines
// SDF_PARTICLE_DIFFERENCES and its own sdfParticleDifferences with the same points
// (sdfParticleCorner) and the same arithmetic (sdfParticleGradient).
vec3 sdfParticleCorner(vec3 p, float e, int i)
{
  float x = (i == 0 || i == 3) ? e : -e;
  float y = (i >= 2) ? e : -e;
  float z = (i == 1 || i == 3) ? e : -e;
  return p + vec3(x, y, z);
}

vec3 sdfParticleGradient(float f0, float f1, float f2, float f3)
{
  return vec3((f0 - f1) + (f3 - f2), (f2 - f0) + (f3 - f1), (f1 - f0) + (f3 - f2)) * 0.5f;
}

// sdfParticleDifferencesAndValue(p, e, q): the differences at p and, as w, sdfMap(q),
// for a caller that needs both (a contact: the normal ahead, the distance at the contact
// point); the same values as the two calls.
#ifndef SDF_PARTICLE_DIFFERENCES
vec3 sdfParticleDifferences(vec3 p, float e)
{
  return sdfParticleGradient(sdfMap(sdfParticleCorner(p, e, 0)),
    sdfMap(sdfParticleCorner(p, e, 1)), sdfMap(sdfParticleCorner(p, e, 2)),
    sdfMap(sdfParticleCorner(p, e, 3)));
}

vec4 sdfParticleDifferencesAndValue(vec3 p, float e, vec3 q)
{
  return vec4(sdfParticleDifferences(p, e), sdfMap(q));
}
#endif

// Unit normal from the SDF gradient by tetrahedral differences, or the zero vector where
// the gradient vanishes. Their error is small against the curvature of the surfaces a
// ball touches, so the step e can be a good fraction of the radius; a large step keeps
// the rounding of sdfMap (which differs by an ulp between GPU and CPU) from turning the
// normal: its error is about ulp(d) / e.
vec3 sdfParticleUnit(vec3 g)
{
  float l = length(g);
  return (l > 1e-30f) ? g * (1.0f / l) : vec3(0.0f);
}

vec3 sdfParticleNormal(vec3 p, float e)
{
  return sdfParticleUnit(sdfParticleDifferences(p, e));
}

// Normal of the surface a ball at p touches while moving along dir (unit, or zero): the
// gradient a little beyond the centre along the motion. Where several surfaces are about
// equally close (a concave corner) the gradient at the centre blends them; ahead of the
// ball the one it moves into is the closest, and its normal is the one to respond to.
vec3 sdfParticleContactNormal(vec3 p, vec3 dir, float e)
{
  return sdfParticleNormal(p + dir * (3.0f * e), e);
}

// Contact response at normal n with `remaining` time left in the sub-step: reflection
// with restitution, Coulomb friction limited by the normal impulse, resting contact.
SDFParticleContact sdfParticleRespond(
  vec3 v, vec3 a, vec3 n, float remaining, SDFParticleParameters k)
{
  SDFParticleContact c;
  c.Velocity = v;
  c.Acceleration = a;
  if (dot(n, n) < 0.5f)
  {
    return c;
  }
  float vn = dot(v, n);
  float support = max(-dot(a, n), 0.0f); // acceleration pressing the ball into the surface
  float newVn = vn;
  if (vn < 0.0f)
  {
    // A rebound slower than two sub-steps of gravity is not kept: it would only come
    // back in the next sub-step (the jitter of a resting ball).
    newVn = (-vn > 2.0f * support * k.TimeStep) ? -k.Restitution * vn : 0.0f;
  }
  float impulse = newVn - vn > 0.0f ? newVn - vn : 0.0f;
  vec3 vt = v - n * vn;
  vec3 at = a;
  bool resting = support > 0.0f && newVn <= support * k.TimeStep;
  if (resting)
  {
    // The support force cancels the normal acceleration for the rest of the sub-step and
    // its impulse feeds friction; the tangential acceleration goes into the velocity
    // before friction, so static friction holds a ball on a slope without creeping.
    newVn = 0.0f;
    at = vec3(0.0f);
    vt = vt + (a + n * support) * remaining;
    impulse = impulse + support * remaining;
  }
  float vtl = length(vt);
  float keep = (vtl > 0.0f) ? max(1.0f - k.Friction * impulse / vtl, 0.0f) : 0.0f;
  c.Velocity = vt * keep + n * newVn;
  c.Acceleration = at;
  return c;
}

// A ball after push-out, and its d - r where Known (the loop ended on an evaluation at
// the final centre), so that the caller need not evaluate there again.
struct SDFParticlePushed
{
  SDFParticle Ball;
  float Distance;
  bool Known;
};

// Pushes an overlapping ball out along the normal, once per iteration (a concave corner
// needs one per face), and removes the velocity into the surface. d is the ball's d - r
// at its centre, which the caller has always just computed.
SDFParticlePushed sdfParticlePushOut(SDFParticle b, float d, SDFParticleParameters k)
{
  float e = 0.1f * b.Radius;
  bool known = true;
  for (int i = 0; i < k.PushOutIterations; ++i)
  {
    if (i > 0)
    {
      d = sdfParticleDistance(b.Position, k.InvLipschitz) - b.Radius;
      known = true;
    }
    if (d >= 0.0f)
    {
      break;
    }
    vec3 p = b.Position;
    vec3 g = sdfParticleDifferences(p, e);
    float l = length(g);
    if (!(l > 1e-30f))
    {
      break;
    }
    vec3 n = g * (1.0f / l);
    // A Newton step on d: its slope along n is the gradient of sdfMap / L, about 1 / L
    // for an exact SDF under a Lipschitz correction. Moving by the gap alone would close
    // only that fraction of it per iteration (8 iterations and still inside, for a ball
    // that a twisted column pushes); divided by the slope it lands on d = 0. The slope
    // is kept within [1 / (2 L), 1] where the gradient is not to be trusted.
    float slope = clamp(l * k.InvLipschitz / (2.0f * e), 0.5f * k.InvLipschitz, 1.0f);
    // A hair beyond contact, so that rounding leaves the ball outside.
    b.Position = p + n * ((1e-6f * b.Radius - d) / slope);
    known = false;
    float vn = dot(b.Velocity, n);
    if (vn < 0.0f)
    {
      b.Velocity = b.Velocity - n * vn;
    }
  }
  SDFParticlePushed o;
  o.Ball = b;
  o.Distance = d;
  o.Known = known;
  return o;
}

// The start of a sub-step: damping, then the two ways a ball can move without touching
// anything, the cached clearance bound (no evaluation) and one evaluation at the centre
// showing that the whole motion stays clear. Done: Ball is the ball after the sub-step.
// Otherwise Ball is the damped ball and Distance its d - r, for sdfParticleSubStep to go on.
// Split out so the GPU can run it alone over all balls first (a pass of one evaluation
// per ball) and the full sub-step only where it is not done.
struct SDFParticleFreeMove
{
  SDFParticle Ball;
  float Distance;
  bool Done;
};

// How far a ball's clearance must reach for it to move one sub-step freely: the length of
// its free motion (damped velocity, gravity) plus the contact skin. The CPU reference asks
// it too, to pick the balls whose centres it evaluates as one batch.
float sdfParticleFreeReach(SDFParticle b, SDFParticleParameters k)
{
  float h = k.TimeStep;
  vec3 v = b.Velocity * (1.0f / (1.0f + k.Damping * h));
  return length(v * h + k.Gravity * (0.5f * h * h)) + 1e-3f * b.Radius;
}

// known: centre is the ball's d - r at its centre, evaluated already (the CPU reference
// evaluates the centres of many balls as one batch); otherwise it is evaluated here.
SDFParticleFreeMove sdfParticleFreeSubStepFrom(
  SDFParticle b, SDFParticleParameters k, bool known, float centre)
{
  float reach = sdfParticleFreeReach(b, k);
  float r = b.Radius;
  float h = k.TimeStep;

  b.Velocity = b.Velocity * (1.0f / (1.0f + k.Damping * h));
  vec3 p = b.Position;
  vec3 v = b.Velocity;
  vec3 a = k.Gravity;

  // Conservative advancement: Spare holds a lower bound of d - r at the centre from the
  // last clear sub-step (0: unknown). While it exceeds the motion, the ball moves without
  // evaluating the SDF at all; the result is the same as with the evaluation. Otherwise
  // one evaluation at the centre decides: the first piece of sdfParticleSubStep's motion,
  // without tracing (the distance is 1-Lipschitz). Selects rather than early returns: a
  // SIMD rasterizer runs both sides anyway, and one exit keeps its lane masks simple.
  vec3 freeDelta = v * h + a * (0.5f * h * h);
  float freeL = length(freeDelta);
  bool bounded = b.Spare >= reach;
  float d = bounded ? 0.0f : (known ? centre : sdfParticleDistance(p, k.InvLipschitz) - r);
  bool clear = !bounded && d >= reach;
  SDFParticleFreeMove m;
  m.Done = bounded || clear;
  m.Ball = b;
  m.Ball.Position = m.Done ? p + freeDelta : p;
  m.Ball.Velocity = m.Done ? v + a * h : v;
  m.Ball.Spare = bounded ? b.Spare - freeL : (clear ? d - freeL : b.Spare);
  m.Distance = d;
  return m;
}

SDFParticleFreeMove sdfParticleFreeSubStep(SDFParticle b, SDFParticleParameters k)
{
  return sdfParticleFreeSubStepFrom(b, k, false, 0.0f);
}

SDFParticle sdfParticleSubStep(SDFParticle b, SDFParticleParameters k, bool known, float centre)
{
  SDFParticleFreeMove m = sdfParticleFreeSubStepFrom(b, k, known, centre);
  if (m.Done)
  {
    return m.Ball;
  }
  b = m.Ball;
  float r = b.Radius;
  float skin = 1e-3f * r;    // contact tolerance
  float minStep = 0.5f * r;  // smallest tracing step: below r, so no wall is crossed
  float e = 0.1f * r;        // gradient step
  float h = k.TimeStep;
  vec3 p = b.Position;
  vec3 v = b.Velocity;
  vec3 a = k.Gravity;
  float d = m.Distance;
  if (d < 0.0f)
  {
    SDFParticlePushed o = sdfParticlePushOut(b, d, k);
    b = o.Ball;
    p = b.Position;
    v = b.Velocity;
    d = o.Known ? o.Distance : sdfParticleDistance(p, k.InvLipschitz) - r;
  }
  if (d < skin)
  {
    vec3 motion = v * h + a * (0.5f * h * h);
    float ml = length(motion);
    vec3 dir = (ml > 0.0f) ? motion * (1.0f / ml) : vec3(0.0f);
    SDFParticleContact c = sdfParticleRespond(v, a, sdfParticleContactNormal(p, dir, e), h, k);
    v = c.Velocity;
    a = c.Acceleration;
  }

  float remaining = h;
  bool atP = true;         // d is the distance at p (the final push-out starts from it)
  bool clear = false;      // the whole motion stayed clear of the surface
  float clearBound = 0.0f; // then: the clearance bound at the new centre
  for (int seg = 0; seg < SDF_PARTICLE_SEGMENTS; ++seg)
  {
    vec3 delta = v * remaining + a * (0.5f * remaining * remaining);
    float L = length(delta);
    if (d >= L + skin || L <= 1e-6f * r)
    {
      // The ball cannot reach the surface in this piece (or does not move): no tracing.
      p = p + delta;
      v = v + a * remaining;
      clear = seg == 0 && d >= L + skin;
      clearBound = d - L; // the centre moved by L and the distance is 1-Lipschitz
      atP = false;
      remaining = 0.0f;
      break;
    }
    float s = 0.0f;
    float dPrev = d;
    float sHit = -1.0f;
    for (int i = 0; i < SDF_PARTICLE_MARCH_STEPS; ++i)
    {
      float sNext = min(s + max(dPrev, minStep) / L, 1.0f);
      vec3 q = p + delta * sNext;
      float dNext = sdfParticleDistance(q, k.InvLipschitz) - r;
      // A contact is a distance below the skin that is still decreasing, or a real
      // overlap; a ball sliding along the surface keeps its distance and goes on.
      if (dNext < skin && (dNext < dPrev - 0.25f * skin || dNext < -skin))
      {
        float w = (dPrev > dNext) ? clamp(max(dPrev, 0.0f) / (dPrev - dNext), 0.0f, 1.0f) : 0.0f;
        sHit = s + (sNext - s) * w;
        break;
      }
      s = sNext;
      dPrev = dNext;
      if (s >= 1.0f)
      {
        break;
      }
    }
    if (sHit < 0.0f)
    {
      // No contact (or out of tracing steps: the ball stops where tracing stopped).
      p = p + delta * s;
      v = v + a * (remaining * s);
      d = dPrev; // evaluated at p + delta * s, this very point
      remaining = 0.0f;
      break;
    }
    // The surface that was hit: the one ahead of the contact point. Taken after the loop,
    // not at the break: a SIMD rasterizer runs a loop's body for every lane until the
    // last lane leaves, so 4 evaluations inside would cost every tracing step.
    // With it, the distance at the contact point, where the next piece starts.
    p = p + delta * sHit;
    vec3 dir = delta * (1.0f / L);
    vec4 hit = sdfParticleDifferencesAndValue(p + dir * (3.0f * e), e, p);
    vec3 nHit = sdfParticleUnit(vec3(hit.x, hit.y, hit.z));
    // Time is taken proportional to the chord: exact for straight motion and close for
    // the short parabola of one sub-step.
    float t = remaining * sHit;
    v = v + a * t;
    remaining = remaining - t;
    SDFParticleContact c = sdfParticleRespond(v, a, nHit, remaining, k);
    v = c.Velocity;
    a = c.Acceleration;
    d = hit.w * k.InvLipschitz - r;
  }

  b.Position = p;
  b.Velocity = v;
  b.Spare = clear ? clearBound : 0.0f;
  if (!clear)
  {
    b = sdfParticlePushOut(b, atP ? d : sdfParticleDistance(p, k.InvLipschitz) - r, k).Ball;
  }
  return b;
}

// The free part of a whole step: the sub-steps that sdfParticleFreeSubStep finishes, in
// order. Done: Ball is exactly what sdfParticleStep returns; otherwise the ball needs the
// full step (from its start).
SDFParticleFreeMove sdfParticleFreeStep(SDFParticle b, SDFParticleParameters k)
{
  SDFParticleFreeMove m;
  m.Ball = b;
  m.Distance = 0.0f;
  m.Done = true;
  if (!(b.Radius > 0.0f))
  {
    return m;
  }
  if (k.SDFChanged != 0)
  {
    m.Ball.Spare = 0.0f;
  }
  for (int i = 0; i < k.SubSteps; ++i)
  {
    m = sdfParticleFreeSubStep(m.Ball, k);
    if (!m.Done)
    {
      break;
    }
  }
  return m;
}

// known, centre: as for sdfParticleFreeSubStepFrom, for the first sub-step.
SDFParticle sdfParticleStepFrom(SDFParticle b, SDFParticleParameters k, bool known, float centre)
{
  if (!(b.Radius > 0.0f))
  {
    return b;
  }
  if (k.SDFChanged != 0)
  {
    b.Spare = 0.0f;
  }
  for (int i = 0; i < k.SubSteps; ++i)
  {
    b = sdfParticleSubStep(b, k, known && i == 0, centre);
  }
  return b;
}

SDFParticle sdfParticleStep(SDFParticle b, SDFParticleParameters k)
{
  return sdfParticleStepFrom(b, k, false, 0.0f);
}
