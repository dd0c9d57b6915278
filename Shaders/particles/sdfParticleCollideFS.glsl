// sdfParticleCollideFS.glsl -- SDFTrace ball-ball collisions on the GPU: the fragment
// shader of the three kinds of full-screen pass of vtkSDFParticleGPUCollisions, chosen by
// the define the SDF CollidePass Dec tag receives.
//
// The cell list is a texture of (cell key, ball texel) pairs, RG32F, one pair per texel
// of a power-of-two texture (sdfParticleCells, width a power of two):
// - SDF_PARTICLE_KEYS: pair i is the key of the ball in particle texel i (the balls'
//   centres in sdfParticlePositionRadius) and i; unused and padding texels get the key
//   2^24, above every cell's, so they sort last;
// - SDF_PARTICLE_SORT: one merge step (sdfParticleSortSpan k, sdfParticleSortStride j) of
//   a bitonic sort of the pairs by (key, texel): after all of them the pairs are in the
//   order of the CPU reference's counting sort (by key, then by index);
// - SDF_PARTICLE_COUNT: the first half of a Jacobi pass: each ball walks the 27 cells
//   around it (a binary search for the first pair of each row of three) and writes the number of its
//   approaching pairs (sdfParticleBallCount) into sdfParticleCounts' texel;
// - otherwise, the second half: the same walk sums sdfParticleBallRespond over the balls
//   there, all read from the "read" set with their counts, and writes the ball's
//   corrected centre and velocity (sdfParticleBallApply: pushed out of the SDF where the
//   move took it in).
// Fills: the SDF Collide Dec tag with sdfParticleCollide.glsl and, in the response pass,
// the SDF Scene and ParticleStep Dec tags as sdfParticlePassFS.glsl's; VTK's System and Output
// Dec tags are filled by its shader cache.

//VTK::System::Dec
//SDF::CollidePass::Dec
//VTK::Output::Dec

in vec2 texCoord;

uniform sampler2D sdfParticlePositionRadius;
uniform sampler2D sdfParticleVelocity;
uniform sampler2D sdfParticleCells;
uniform sampler2D sdfParticleCounts; // per ball: its number of approaching pairs
uniform int sdfParticleCellsWidthLog2;
uniform int sdfParticleCellCount; // pairs in sdfParticleCells, a power of two
uniform int sdfParticleSortSpan;
uniform int sdfParticleSortStride;
uniform float sdfParticleInvCell;
uniform float sdfParticleBallRestitution;
uniform float sdfParticleInvLipschitz;
uniform int sdfParticlePushOutIterations;

// The response pass only: the scene (sdfMap) and the shared step, for the push-out.
//SDF::Scene::Dec
//SDF::ParticleStep::Dec

//SDF::Collide::Dec

const float sdfParticleNoKey = 16777216.0;

ivec2 sdfParticleTexelOf(int i, int widthLog2)
{
  return ivec2(i & ((1 << widthLog2) - 1), i >> widthLog2);
}

ivec2 sdfParticleBallTexel(int t)
{
  int w = textureSize(sdfParticlePositionRadius, 0).x;
  return ivec2(t - (t / w) * w, t / w);
}

vec2 sdfParticleEntry(int i)
{
  return texelFetch(sdfParticleCells, sdfParticleTexelOf(i, sdfParticleCellsWidthLog2), 0).xy;
}

// The index of the first pair whose key is not below key (the count when none).
int sdfParticleFirstPair(float key)
{
  int lo = 0;
  for (int step = sdfParticleCellCount >> 1; step > 0; step >>= 1)
  {
    if (sdfParticleEntry(lo + step - 1).x < key)
    {
      lo += step;
    }
  }
  return sdfParticleEntry(lo).x < key ? lo + 1 : lo;
}

// The texel this fragment writes, of a target of the given size.
ivec2 sdfParticleTarget(ivec2 size)
{
  return ivec2(texCoord * vec2(size));
}

void main()
{
#if defined(SDF_PARTICLE_KEYS) || defined(SDF_PARTICLE_SORT)
  int cellsWidth = 1 << sdfParticleCellsWidthLog2;
  ivec2 target = sdfParticleTarget(ivec2(cellsWidth, sdfParticleCellCount / cellsWidth));
  int i = (target.y << sdfParticleCellsWidthLog2) + target.x;
#endif
#if defined(SDF_PARTICLE_KEYS)
  ivec2 size = textureSize(sdfParticlePositionRadius, 0);
  float key = sdfParticleNoKey;
  if (i < size.x * size.y)
  {
    vec4 pr = texelFetch(sdfParticlePositionRadius, sdfParticleBallTexel(i), 0);
    key = pr.w > 0.0 ? sdfParticleCellKey(sdfParticleCell(pr.xyz, sdfParticleInvCell)) : key;
  }
  gl_FragData[0] = vec4(key, float(i), 0.0, 0.0);
#elif defined(SDF_PARTICLE_SORT)
  int l = i ^ sdfParticleSortStride;
  vec2 a = sdfParticleEntry(i);
  vec2 b = sdfParticleEntry(l);
  bool aFirst = a.x < b.x || (a.x == b.x && a.y < b.y);
  bool ascending = (i & sdfParticleSortSpan) == 0;
  // The lower index of the two keeps the first of the pair in an ascending run.
  bool keepA = (i < l) == (ascending == aFirst);
  gl_FragData[0] = vec4(keepA ? a : b, 0.0, 0.0);
#else
  ivec2 texel = sdfParticleTarget(textureSize(sdfParticlePositionRadius, 0));
  int t = texel.y * textureSize(sdfParticlePositionRadius, 0).x + texel.x;
  vec4 pr = texelFetch(sdfParticlePositionRadius, texel, 0);
  vec4 vs = texelFetch(sdfParticleVelocity, texel, 0);
#if defined(SDF_PARTICLE_COUNT)
  float count = 0.0;
#else
  float count = texelFetch(sdfParticleCounts, texel, 0).x;
  SDFParticleBallResponse c = sdfParticleBallNone();
#endif
  if (pr.w > 0.0)
  {
    // The 27 cells around the ball, in the order of the CPU reference (rows along x).
    vec3 cell = sdfParticleCell(pr.xyz, sdfParticleInvCell);
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        // The row's three cells, as one run of keys unless the row wraps.
        float first = sdfParticleCellKey(cell + vec3(-1.0, float(dy), float(dz)));
        bool joined = sdfParticleCellKey(cell + vec3(1.0, float(dy), float(dz))) == first + 2.0;
        for (int dx = -1; dx <= (joined ? -1 : 1); ++dx)
        {
          float lo = joined ? first : sdfParticleCellKey(cell + vec3(float(dx), float(dy), float(dz)));
          float hi = joined ? first + 2.0 : lo;
          for (int s = sdfParticleFirstPair(lo); s < sdfParticleCellCount; ++s)
          {
            vec2 entry = sdfParticleEntry(s);
            if (entry.x > hi)
            {
              break;
            }
            int j = int(entry.y);
            if (j != t)
            {
              ivec2 tj = sdfParticleBallTexel(j);
              vec4 prj = texelFetch(sdfParticlePositionRadius, tj, 0);
              vec4 vsj = texelFetch(sdfParticleVelocity, tj, 0);
              SDFParticleBallPair q = sdfParticleBallPairOf(
                pr.xyz, vs.xyz, pr.w, prj.xyz, vsj.xyz, prj.w, t < j ? 1.0 : -1.0);
#if defined(SDF_PARTICLE_COUNT)
              count = sdfParticleBallCount(count, q);
#else
              c = sdfParticleBallRespond(c, q, count, texelFetch(sdfParticleCounts, tj, 0).x,
                sdfParticleBallRestitution);
#endif
            }
          }
        }
      }
    }
  }
#if defined(SDF_PARTICLE_COUNT)
  gl_FragData[0] = vec4(count, 0.0, 0.0, 0.0);
#else
  SDFParticle b;
  b.Position = pr.xyz;
  b.Radius = pr.w;
  b.Velocity = vs.xyz;
  b.Spare = vs.w;
  if (pr.w > 0.0)
  {
    b = sdfParticleBallApply(b, c, sdfParticleInvLipschitz, sdfParticlePushOutIterations);
  }
  gl_FragData[0] = vec4(b.Position, b.Radius);
  gl_FragData[1] = vec4(b.Velocity, b.Spare);
#endif
#endif
}
