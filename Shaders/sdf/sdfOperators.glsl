// sdfOperators.glsl -- SDFTrace shared operators on distances (and on colour vectors).
//
// Shared between GLSL and C++ like sdfPrimitives.glsl. The vec4 variants carry
// (distance, r, g, b) so per-node colours follow the same CSG as the distances.

float sdfUnion(float a, float b) { return min(a, b); }
float sdfIntersection(float a, float b) { return max(a, b); }
float sdfDifference(float a, float b) { return max(a, -b); }

vec4 sdfUnionC(vec4 a, vec4 b) { return (a.x < b.x) ? a : b; }
vec4 sdfIntersectionC(vec4 a, vec4 b) { return (a.x > b.x) ? a : b; }
vec4 sdfDifferenceC(vec4 a, vec4 b)
{
  return (a.x > -b.x) ? a : vec4(-b.x, b.y, b.z, b.w);
}

// Polynomial smooth minimum with blend radius k (k > 0). Its gradient is a convex
// combination of the children's, so the Lipschitz constant is the larger of theirs; it
// equals min(a, b) where |a - b| >= k.
float sdfSmoothUnion(float a, float b, float k)
{
  float h = max(k - abs(a - b), 0.0f) / k;
  return min(a, b) - h * h * k * 0.25f;
}
float sdfSmoothIntersection(float a, float b, float k)
{
  return -sdfSmoothUnion(-a, -b, k);
}
float sdfSmoothDifference(float a, float b, float k)
{
  return -sdfSmoothUnion(-a, b, k);
}

// Weight of b in the smooth minimum, used to blend colours.
float sdfSmoothWeight(float a, float b, float k)
{
  return clamp(0.5f + 0.5f * (a - b) / k, 0.0f, 1.0f);
}
vec4 sdfSmoothUnionC(vec4 a, vec4 b, float k)
{
  float w = sdfSmoothWeight(a.x, b.x, k);
  vec3 c = mix(vec3(a.y, a.z, a.w), vec3(b.y, b.z, b.w), w);
  return vec4(sdfSmoothUnion(a.x, b.x, k), c.x, c.y, c.z);
}
vec4 sdfSmoothIntersectionC(vec4 a, vec4 b, float k)
{
  float w = sdfSmoothWeight(-a.x, -b.x, k);
  vec3 c = mix(vec3(a.y, a.z, a.w), vec3(b.y, b.z, b.w), w);
  return vec4(sdfSmoothIntersection(a.x, b.x, k), c.x, c.y, c.z);
}
vec4 sdfSmoothDifferenceC(vec4 a, vec4 b, float k)
{
  float w = sdfSmoothWeight(-a.x, b.x, k);
  vec3 c = mix(vec3(a.y, a.z, a.w), vec3(b.y, b.z, b.w), w);
  return vec4(sdfSmoothDifference(a.x, b.x, k), c.x, c.y, c.z);
}

// Linear blend of two distances with factor t (the default scene's box/torus morph).
float sdfBlend(float a, float b, float t) { return mix(a, b, t); }
vec4 sdfBlendC(vec4 a, vec4 b, float t) { return mix(a, b, t); }

// Rounding grows the surface by r; onion turns a solid into a shell of half thickness th.
float sdfRound(float d, float r) { return d - r; }
float sdfOnion(float d, float th) { return abs(d) - th; }

// Culling test of an operator's child whose box has centre c and half sizes h: false
// where p lies outside the box by at least t, where the child's value, at least its
// distance to the box there, cannot be below t (t is the value below which the child
// would change the operator's result; with t <= 0 only a point inside the box passes).
// sdfBox(p - c, h) < max(t, 0), compared squared: no square root.
bool sdfBoxNearer(vec3 p, vec3 c, vec3 h, float t)
{
  vec3 q = abs(p - c) - h;
  vec3 m = max(q, vec3(0.0f));
  return t > 0.0f ? dot(m, m) < t * t : max(q.x, max(q.y, q.z)) < 0.0f;
}

// Keeps a node whose Lipschitz constant L only holds inside the box [lo, hi] a global
// bound: d is the node evaluated at p clamped into the box; outside, L times the box
// distance takes over. Both terms are L-Lipschitz everywhere, so their max is too, and
// the zero set is unchanged while the surface stays strictly inside the box.
float sdfClampToRegion(float d, vec3 p, vec3 lo, vec3 hi, float L)
{
  vec3 c = (lo + hi) * 0.5f;
  vec3 h = (hi - lo) * 0.5f;
  return max(d, L * sdfBox(p - c, h));
}
