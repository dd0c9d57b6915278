// sdfParticleCollide.glsl -- SDFTrace ball-ball collisions: the cell of a ball, the
// response of one pair and its application to the ball, shared by the GPU pass
// (sdfParticleCollideFS.glsl) and the CPU reference (vtkSDFParticleCollisions, inside a
// namespace with `using namespace glm;`). sdfParticleBallApply, defined with
// SDF_PARTICLE_BALL_APPLY, needs sdfParticleStep.glsl before this file.
// The same common subset as sdfParticleStep.glsl: float literals with `f`, no swizzles,
// no out/inout parameters.
//
// Cells: a uniform grid of cubes of side Cell (the largest ball diameter), their integer
// coordinates taken modulo 256 per axis, so a cell's key (x + 256 (y + 256 z)) is an
// integer below 2^24, exact in a float. The 27 cells around a ball have distinct keys;
// balls farther apart may share a key and are rejected by their distance. Two balls that
// overlap are in neighbouring cells.
//
// A pair in contact (centre distance below the sum of the radii): the balls move apart
// along the line of centres, and when they approach each other (touching within a skin
// of 10^-3 of the sum of the radii, so a pair that an earlier pass pushed exactly apart
// still counts) they exchange (1 + restitution) times the approach speed along that line
// (equal masses), each half. A pass computes every pair from the state before it (Jacobi):
// - the push of a ball is the sum over its overlapping pairs of half the overlap along
//   the normal, shortened to the largest of those halves: a ball pressed by several
//   neighbours from one side is not pushed several times over (the plain sum makes a
//   pile oscillate), one deep overlap among shallow ones is still resolved in one pass;
// - a pair's velocity exchange is scaled by 1 / the larger of its two balls' numbers of
//   approaching pairs (counted in a pass before), the same for both balls, so the pair's
//   response to them is exactly opposite and momentum is kept up to the rounding of the
//   sums, and a ball that meets several others at once is not sent back by each of them
//   in full (which makes energy; what the scale holds back, later passes add).
// The order of the balls does not matter.

// The integer coordinates of the cell holding p (invCell: 1 / the cell's side).
vec3 sdfParticleCell(vec3 p, float invCell)
{
  return floor(p * invCell);
}

// The key of cell c (integer coordinates): an integer in [0, 2^24).
float sdfParticleCellKey(vec3 c)
{
  vec3 m = c - 256.0f * floor(c * (1.0f / 256.0f));
  return m.x + 256.0f * (m.y + 256.0f * m.z);
}

// One pair seen from ball i.
struct SDFParticleBallPair
{
  vec3 Normal;    // from j to i
  float Overlap;  // > 0: in contact
  float Approach; // < 0: approaching (the normal speed of i relative to j)
};

// The pair of ball i (centre pi, velocity vi, radius ri) with ball j. side is +1 or -1,
// opposite for i and j: the normal when the centres coincide.
SDFParticleBallPair sdfParticleBallPairOf(
  vec3 pi, vec3 vi, float ri, vec3 pj, vec3 vj, float rj, float side)
{
  SDFParticleBallPair q;
  q.Normal = vec3(side, 0.0f, 0.0f);
  q.Overlap = 0.0f;
  q.Approach = 0.0f;
  vec3 d = pi - pj;
  float dist2 = dot(d, d);
  float reach = ri + rj;
  float touch = reach * 1.001f;
  if (rj > 0.0f && dist2 < touch * touch)
  {
    float dist = sqrt(dist2);
    q.Normal = dist > 1e-6f * reach ? d * (1.0f / dist) : q.Normal;
    q.Overlap = max(reach - dist, 0.0f);
    q.Approach = min(dot(vi - vj, q.Normal), 0.0f);
  }
  return q;
}

// The number of approaching pairs of a ball, with pair q.
float sdfParticleBallCount(float count, SDFParticleBallPair q)
{
  return count + (q.Approach < 0.0f ? 1.0f : 0.0f);
}

// The sum of the responses of a ball's contacts.
struct SDFParticleBallResponse
{
  vec3 Push;     // the position correction
  float Largest; // the largest push of one pair
  vec3 Impulse;  // the velocity change
};

// Adds the response to pair q of ball i, whose count of approaching pairs is ci, j's cj.
SDFParticleBallResponse sdfParticleBallRespond(
  SDFParticleBallResponse c, SDFParticleBallPair q, float ci, float cj, float restitution)
{
  if (q.Overlap > 0.0f)
  {
    c.Push = c.Push + (0.5f * q.Overlap) * q.Normal;
    c.Largest = max(c.Largest, 0.5f * q.Overlap);
  }
  if (q.Approach < 0.0f)
  {
    c.Impulse = c.Impulse -
      (0.5f * (1.0f + restitution) * q.Approach / max(max(ci, cj), 1.0f)) * q.Normal;
  }
  return c;
}

// The response of a ball that has not met any other.
SDFParticleBallResponse sdfParticleBallNone()
{
  SDFParticleBallResponse c;
  c.Push = vec3(0.0f);
  c.Largest = 0.0f;
  c.Impulse = vec3(0.0f);
  return c;
}

#ifdef SDF_PARTICLE_BALL_APPLY
// Needs sdfParticleStep.glsl (and so sdfMap) before it: the ball after its response,
// moved and its velocity changed, then pushed out of the SDF where the move may have
// taken it in (where the clearance bound in Spare does not cover the move; the bound
// is kept a bound). Without this, the balls that a pile presses against a wall would sink
// into it until the next step's push-out, which would press them back into the pile.
SDFParticle sdfParticleBallApply(
  SDFParticle b, SDFParticleBallResponse c, float invLipschitz, int pushOutIterations)
{
  SDFParticleParameters k; // what the push-out reads, and no motion
  k.Gravity = vec3(0.0f);
  k.TimeStep = 0.0f;
  k.Restitution = 0.0f;
  k.Friction = 0.0f;
  k.Damping = 0.0f;
  k.InvLipschitz = invLipschitz;
  k.PushOutIterations = pushOutIterations;
  k.SubSteps = 1;
  k.SDFChanged = 0;
  float sum = length(c.Push);
  float moved = min(sum, c.Largest);
  b.Position = b.Position + (sum > moved ? c.Push * (moved / sum) : c.Push);
  b.Velocity = b.Velocity + c.Impulse;
  if (moved <= b.Spare)
  {
    b.Spare = b.Spare - moved;
  }
  else
  {
    float d = sdfParticleDistance(b.Position, k.InvLipschitz) - b.Radius;
    if (d < 0.0f)
    {
      b = sdfParticlePushOut(b, d, k).Ball;
      b.Spare = 0.0f;
    }
    else
    {
      b.Spare = d;
    }
  }
  return b;
}
#endif
