/**
 * @file   vtkSDFChildBVH.h
 * @brief  A bounding volume hierarchy over a union's run of same-kind primitives, for
 *         the C++ evaluation and as GPU data (not installed).
 *
 * sdftrace::ChildBVH splits the children's boxes at the median of their centres along
 * the widest axis, down to leaves of at most LeafSize elements, so the shape of the tree
 * (CountNodes(), CountDepth()) depends only on the number of elements: the emitted loop
 * bounds and stack size are structure, the boxes and element order are data. Min() folds
 * the run into a value d by min, opening a node only where its box may hold a value
 * below d (sdfBoxNearer with the boxes padded as vtkSDFFoldNode's culling boxes), the
 * child on the point's side of the split first. A child's value outside its box is at
 * least the distance to the box (vtkSDFNode::ComputeBounds), so every element skipped
 * has a value of at least d and the result is the plain min bit for bit.
 * Pack() lays the tree and the elements' packed values out as RGBA float texels, and
 * WriteGLSL() fills Shaders/sdf/sdfChildBVH.glsl, the same traversal on the GPU.
 */
#ifndef vtkSDFChildBVH_h
#define vtkSDFChildBVH_h

#include "vtkSDFShared.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace sdftrace
{
class ChildBVH
{
public:
  /** The most elements in a leaf. */
  static constexpr int LeafSize = 4;
  /** Texels per row of the GPU data (a 2D texture; the shader's `i & 1023`). */
  static constexpr int DataWidth = 1024;

  /** Builds the tree over element boxes given as (xmin, xmax, ymin, ymax, zmin, zmax). */
  void Build(const std::vector<double>& boxes);

  /** The number of elements, nodes and the depth (inner nodes on the longest path). */
  int GetNumberOfElements() const { return static_cast<int>(this->Elements.size()); }
  static int CountNodes(int elements);
  static int CountDepth(int elements);

  /** d folded by min with value(i) of each element i that may be below it. */
  template <typename Value>
  float Min(const glm::vec3& p, float d, Value value) const
  {
    this->Visit(p, d, [&](int i) { d = std::min(d, value(i)); });
    return d;
  }

  /** The element whose value is the least one below best (-1: none); best becomes it. */
  template <typename Value>
  int Nearest(const glm::vec3& p, float& best, Value value) const
  {
    int nearest = -1;
    this->Visit(p, best,
      [&](int i)
      {
        const float v = value(i);
        if (v < best)
        {
          best = v;
          nearest = i;
        }
      });
    return nearest;
  }

  /**
   * The GPU data: the nodes, then each element's packed values in leaf order, `stride`
   * texels (4 floats) each; values(i) gives element i's floats. Padded to whole rows.
   */
  template <typename Values>
  void Pack(std::vector<float>& texels, int stride, Values values) const
  {
    this->PackNodes(texels);
    for (int i : this->Elements)
    {
      const std::vector<float>& v = values(i);
      const size_t at = texels.size();
      texels.resize(at + 4 * static_cast<size_t>(stride), 0.0f);
      std::copy(v.begin(), v.begin() + std::min<size_t>(v.size(), 4 * stride), texels.begin() + at);
    }
    const size_t row = 4 * static_cast<size_t>(DataWidth);
    texels.resize((texels.size() + row - 1) / row * row, 0.0f);
  }

  /**
   * The run's GLSL: `float <name>(vec3 p, float d)` and `vec4 <name>c(vec3 p, vec4 d)`
   * folding the run into d as Min() and Nearest() do, reading `sampler` laid out by
   * Pack(). elementBody computes the element's value from its texels t0, t1, ... and
   * sets `color` (see sdfChildBVH.glsl).
   */
  std::string WriteGLSL(const std::string& name, const std::string& sampler, int stride,
    const std::string& elementBody) const;

private:
  struct Node
  {
    glm::vec3 Center;
    glm::vec3 Half;
    int Link; // inner: the second child; leaf: the first element (in Elements)
    int Info; // inner: the split axis; leaf: -(number of elements)
  };

  int BuildNode(std::vector<int>& order, int first, int count, const std::vector<double>& boxes);
  void PackNodes(std::vector<float>& texels) const;

  template <typename Leaf>
  void Visit(const glm::vec3& p, const float& best, Leaf leaf) const
  {
    if (this->Nodes.empty())
    {
      return;
    }
    int stack[64];
    int top = 0;
    int node = 0;
    for (;;)
    {
      const Node& n = this->Nodes[static_cast<size_t>(node)];
      if (sdftrace::glsl::sdfBoxNearer(p, n.Center, n.Half, best))
      {
        if (n.Info >= 0)
        {
          const bool leftFirst = p[n.Info] < n.Center[n.Info];
          stack[top++] = leftFirst ? n.Link : node + 1;
          node = leftFirst ? node + 1 : n.Link;
          continue;
        }
        for (int k = 0; k < -n.Info; ++k)
        {
          leaf(this->Elements[static_cast<size_t>(n.Link + k)]);
        }
      }
      if (top == 0)
      {
        return;
      }
      node = stack[--top];
    }
  }

  std::vector<Node> Nodes;
  std::vector<int> Elements; // the elements' indices in leaf order
};
}

#endif
