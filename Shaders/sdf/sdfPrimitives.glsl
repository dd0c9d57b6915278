// sdfPrimitives.glsl -- SDFTrace shared primitive distances.
//
// One source, two compilers: this file is included verbatim by the GLSL tracing
// shader and, inside a namespace with `using namespace glm;`, by the C++ node classes
// (vtkSDFSphere, vtkSDFBox, ...). Keep to the common subset: float literals with `f`,
// no swizzles, no out/inout parameters.
//
// Inputs: a point p in the primitive's own frame (centred at the origin).
// Output: the signed distance (negative inside). All are exact (Lipschitz 1)
// except where a comment says "bound".

float sdfSphere(vec3 p, float r)
{
  return length(p) - r;
}

// Box with half sizes b.
float sdfBox(vec3 p, vec3 b)
{
  vec3 q = abs(p) - b;
  return length(max(q, vec3(0.0f))) + min(max(q.x, max(q.y, q.z)), 0.0f);
}

// Box with half sizes b grown by a rounding radius r (outer half sizes b + r).
float sdfRoundedBox(vec3 p, vec3 b, float r)
{
  return sdfBox(p, b) - r;
}

// Torus in the XZ plane: major radius R (centre to tube centre), minor radius r.
float sdfTorus(vec3 p, float R, float r)
{
  float qx = length(vec2(p.x, p.z)) - R;
  return length(vec2(qx, p.y)) - r;
}

// Capsule: segment from a to b, radius r.
float sdfCapsule(vec3 p, vec3 a, vec3 b, float r)
{
  vec3 pa = p - a;
  vec3 ba = b - a;
  float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-20f), 0.0f, 1.0f);
  return length(pa - ba * h) - r;
}

// Cylinder along Y with radius r and half height h.
float sdfCappedCylinder(vec3 p, float r, float h)
{
  vec2 d = abs(vec2(length(vec2(p.x, p.z)), p.y)) - vec2(r, h);
  return min(max(d.x, d.y), 0.0f) + length(max(d, vec2(0.0f)));
}

// Infinite cylinder along Y with radius r.
float sdfInfiniteCylinder(vec3 p, float r)
{
  return length(vec2(p.x, p.z)) - r;
}

// Capped cone along Y: half height h, radius r1 at y = -h, radius r2 at y = +h.
float sdfCappedCone(vec3 p, float h, float r1, float r2)
{
  vec2 q = vec2(length(vec2(p.x, p.z)), p.y);
  vec2 k1 = vec2(r2, h);
  vec2 k2 = vec2(r2 - r1, 2.0f * h);
  vec2 ca = vec2(q.x - min(q.x, (q.y < 0.0f) ? r1 : r2), abs(q.y) - h);
  vec2 cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0f, 1.0f);
  float s = (cb.x < 0.0f && ca.y < 0.0f) ? -1.0f : 1.0f;
  return s * sqrt(min(dot(ca, ca), dot(cb, cb)));
}

// Half space below the plane dot(p, n) = h (n is unit length).
float sdfPlane(vec3 p, vec3 n, float h)
{
  return dot(p, n) - h;
}

// Ellipsoid with semi-axes r: a bound, not exact. |p/r| - 1 has gradient at most
// 1/min(r), so scaling it by min(r) gives a 1-Lipschitz function with the right zero set.
// Its max with the distance to the bounding box (1-Lipschitz too, <= 0 on and inside the
// ellipsoid) keeps that zero set and makes the value at least the distance to the box
// outside it, which the bounds of round, onion and smooth union rely on.
float sdfEllipsoid(vec3 p, vec3 r)
{
  return max((length(p / r) - 1.0f) * min(r.x, min(r.y, r.z)), sdfBox(p, r));
}

// Field-generator term of one blob centre: 1/|p - s|^2.
float sdfBlobTerm(vec3 p, vec3 s)
{
  vec3 d = p - s;
  return 1.0f / max(dot(d, d), 1e-20f);
}

// Hexagonal prism along Y: a regular hexagon in the XZ plane with apothem r (flat sides
// facing +-Z, corners on +-X at 2r / sqrt(3)), extruded to half height h. The fold by
// the 30-degree mirror maps every point of the hexagon's plane into the sector of the
// side facing +Z; the distance to that side's segment then holds for the whole hexagon.
float sdfHexPrism(vec3 p, float r, float h)
{
  vec2 k = vec2(-0.866025404f, 0.5f);
  vec2 q = abs(vec2(p.x, p.z));
  q = q - 2.0f * min(dot(k, q), 0.0f) * k;
  float side = 0.577350269f * r;
  vec2 e = q - vec2(clamp(q.x, -side, side), r);
  vec2 d = vec2(length(e) * sign(q.y - r), abs(p.y) - h);
  return min(max(d.x, d.y), 0.0f) + length(max(d, vec2(0.0f)));
}
