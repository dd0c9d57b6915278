/**
 * @class   vtkSDFPointBatch
 * @brief   Up to 256 points in structure-of-arrays layout: the input of EvaluateLanes().
 *
 * X[i], Y[i], Z[i] are the coordinates of lane i. Each node's batch evaluation is a loop
 * over lanes that reads the three arrays side by side, so the compiler evaluates several
 * lanes per vector instruction (vtkSDFNode::EvaluateLanes()). The arrays are aligned to
 * 32 bytes (one AVX register). Not wrapped (glm types).
 */
#ifndef vtkSDFPointBatch_h
#define vtkSDFPointBatch_h

#ifndef __VTK_WRAP__
#include <glm/vec3.hpp> // glm::vec3

struct vtkSDFPointBatch
{
  /** The most lanes a batch holds. */
  static constexpr int Capacity = 256;

  alignas(32) float X[Capacity];
  alignas(32) float Y[Capacity];
  alignas(32) float Z[Capacity];

  /** Lane i as a vector. */
  glm::vec3 Get(int i) const { return glm::vec3(this->X[i], this->Y[i], this->Z[i]); }

  /** Sets lane i. */
  void Set(int i, const glm::vec3& p)
  {
    this->X[i] = p.x;
    this->Y[i] = p.y;
    this->Z[i] = p.z;
  }

  /** Lanes 0..n-1 from n points stored one after the other (x, y, z, x, ...). */
  void Load(const glm::vec3* p, int n)
  {
    for (int i = 0; i < n; ++i)
    {
      this->Set(i, p[i]);
    }
  }
};
#endif

#endif
