// sdfDeform.glsl -- SDFTrace shared domain maps for transforms and deformations.
//
// Shared between GLSL and C++ like sdfPrimitives.glsl. Each function maps a point of
// the deformed (outer) space back into the child's space; the node classes divide by
// the Lipschitz constant of this map where it is not an isometry.

// Twist about Y: the child is rotated about Y by the angle k * p.y (right-handed, as
// vtkSDFRotate and sdfBendZ): the point is rotated about Y by -k * p.y.
vec3 sdfTwistY(vec3 p, float k)
{
  float a = -k * p.y;
  float c = cos(a);
  float s = sin(a);
  return vec3(c * p.x + s * p.z, p.y, c * p.z - s * p.x);
}

// The twist's value at a point at distance r from the axis, k = |rate|, d the child's value
// at the twisted point and bound that value over the whole region (sdfClampToRegion of d
// divided by the shear's constant at the region's largest radius). Where d > 0 it is at
// least x, the solution of x * L(r + x) = d for L(rho) = (k rho + sqrt(k^2 rho^2 + 4)) / 2,
// the constant inside the cylinder of radius rho: for every rho >= r, min(d / L(rho),
// rho - r) bounds the distance to the surface inside that cylinder and outside it and is
// 1-Lipschitz, and x is the largest of them; so the value stays 1-Lipschitz and a distance
// bound, and near the axis it is close to d instead of d / L(region).
float sdfTwistBound(float bound, float d, float r, float k)
{
  float dp = max(d, 0.0f);
  float kr = k * r;
  float x = 2.0f * dp / (kr + sqrt(kr * kr + 4.0f + 4.0f * k * dp));
  return d > 0.0f ? max(bound, x) : bound;
}

// Bend in the XY plane: the child is rotated about Z by the angle k * p.x.
vec3 sdfBendZ(vec3 p, float k)
{
  float a = -k * p.x;
  float c = cos(a);
  float s = sin(a);
  return vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}

// Rigid or affine map given as a 3x3 matrix m and offset o: q = m * p + o.
vec3 sdfAffine(vec3 p, mat3 m, vec3 o)
{
  return m * p + o;
}
