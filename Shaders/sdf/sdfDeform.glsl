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
