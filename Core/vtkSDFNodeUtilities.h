/**
 * @file   vtkSDFNodeUtilities.h
 * @brief  Small box and matrix helpers shared by the node classes (not installed).
 */
#ifndef vtkSDFNodeUtilities_h
#define vtkSDFNodeUtilities_h

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sdftrace
{
inline void SetBox(double b[6], const glm::vec3& lo, const glm::vec3& hi)
{
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] = lo[i];
    b[2 * i + 1] = hi[i];
  }
}

inline glm::vec3 BoxMin(const double b[6])
{
  return glm::vec3(b[0], b[2], b[4]);
}

inline glm::vec3 BoxMax(const double b[6])
{
  return glm::vec3(b[1], b[3], b[5]);
}

inline glm::vec3 BoxCorner(const double b[6], int i)
{
  return glm::vec3(b[(i & 1) ? 1 : 0], b[(i & 2) ? 3 : 2], b[(i & 4) ? 5 : 4]);
}

/** Grows b by d on every side. */
inline void PadBox(double b[6], double d)
{
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] -= d;
    b[2 * i + 1] += d;
  }
}

/** Box b grown to contain box o. */
inline void MergeBox(double b[6], const double o[6])
{
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] = std::min(b[2 * i], o[2 * i]);
    b[2 * i + 1] = std::max(b[2 * i + 1], o[2 * i + 1]);
  }
}

/** Box b shrunk to its intersection with box o (may become empty). */
inline void IntersectBox(double b[6], const double o[6])
{
  for (int i = 0; i < 3; ++i)
  {
    b[2 * i] = std::max(b[2 * i], o[2 * i]);
    b[2 * i + 1] = std::min(b[2 * i + 1], o[2 * i + 1]);
  }
}

/** Axis-aligned box of the image of box b under the affine map p -> m * p + t. */
inline void TransformBox(const double b[6], const glm::mat3& m, const glm::vec3& t, double out[6])
{
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(-std::numeric_limits<float>::max());
  for (int i = 0; i < 8; ++i)
  {
    glm::vec3 q = m * BoxCorner(b, i) + t;
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  SetBox(out, lo, hi);
}

/** Rotation by angle (radians) about a unit axis. */
inline glm::mat3 AxisAngle(glm::vec3 axis, float angle)
{
  axis = glm::normalize(axis);
  const float c = std::cos(angle);
  const float s = std::sin(angle);
  const float t = 1.0f - c;
  const float x = axis.x, y = axis.y, z = axis.z;
  // Column-major, like GLSL's mat3.
  return glm::mat3(t * x * x + c, t * x * y + s * z, t * x * z - s * y, t * x * y - s * z,
    t * y * y + c, t * y * z + s * x, t * x * z + s * y, t * y * z - s * x, t * z * z + c);
}

/** A rotation taking the unit vector a onto +Y. */
inline glm::mat3 FrameToY(glm::vec3 a)
{
  a = glm::normalize(a);
  const glm::vec3 y(0.0f, 1.0f, 0.0f);
  glm::vec3 axis = glm::cross(a, y);
  float s = glm::length(axis);
  float c = glm::dot(a, y);
  if (s < 1e-7f)
  {
    return c > 0.0f ? glm::mat3(1.0f) : AxisAngle(glm::vec3(1.0f, 0.0f, 0.0f), 3.14159265f);
  }
  return AxisAngle(axis / s, std::atan2(s, c));
}

inline void PushMat3(std::vector<float>& packed, const glm::mat3& m)
{
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      packed.push_back(m[c][r]);
    }
  }
}

inline glm::mat3 ReadMat3(const std::vector<float>& packed, int i)
{
  glm::mat3 m;
  for (int c = 0; c < 3; ++c)
  {
    for (int r = 0; r < 3; ++r)
    {
      m[c][r] = packed[static_cast<size_t>(i + 3 * c + r)];
    }
  }
  return m;
}

/**
 * Appends the box b as region min (3) and max (3) for sdfClampToRegion(d, p, lo, hi, 1),
 * or a huge box (no clamping) when there is none.
 */
inline void PushRegion(std::vector<float>& packed, bool bounded, const double b[6])
{
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(bounded ? static_cast<float>(b[2 * i]) : -1e30f);
  }
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(bounded ? static_cast<float>(b[2 * i + 1]) : 1e30f);
  }
}

/**
 * Appends the culling box of an operator's child for sdfBoxNearer(): centre (3) and half
 * sizes (3), grown by a few float ulps so that rounding never puts the surface outside
 * it, or a box no point leaves when the child is unbounded.
 */
inline void PushCullingBox(std::vector<float>& packed, bool bounded, const double b[6])
{
  for (int i = 0; i < 3; ++i)
  {
    packed.push_back(bounded ? static_cast<float>(0.5 * (b[2 * i] + b[2 * i + 1])) : 0.0f);
  }
  for (int i = 0; i < 3; ++i)
  {
    const double c = 0.5 * (b[2 * i] + b[2 * i + 1]);
    const double h = 0.5 * (b[2 * i + 1] - b[2 * i]);
    packed.push_back(bounded ? static_cast<float>(h + 1e-6 * (std::abs(c) + std::abs(h))) : 1e30f);
  }
}

/** True when the box has positive extent on every axis. */
inline bool BoxIsValid(const double b[6])
{
  return b[0] < b[1] && b[2] < b[3] && b[4] < b[5];
}
}

#endif
