#include "vtkSDFChildBVH.h"

#include "vtkSDFNodeUtilities.h"

#include "sdfChildBVH.h"

#include <algorithm>
#include <numeric>

namespace sdftrace
{
//------------------------------------------------------------------------------
int ChildBVH::CountNodes(int elements)
{
  return elements <= LeafSize ? 1
                              : 1 + CountNodes(elements / 2) + CountNodes(elements - elements / 2);
}

int ChildBVH::CountDepth(int elements)
{
  // The larger half is the deeper one.
  return elements <= LeafSize ? 0 : 1 + CountDepth(elements - elements / 2);
}

//------------------------------------------------------------------------------
void ChildBVH::Build(const std::vector<double>& boxes)
{
  const int n = static_cast<int>(boxes.size() / 6);
  this->Nodes.clear();
  this->Nodes.reserve(static_cast<size_t>(CountNodes(n)));
  this->Elements.resize(static_cast<size_t>(n));
  std::iota(this->Elements.begin(), this->Elements.end(), 0);
  if (n > 0)
  {
    this->BuildNode(this->Elements, 0, n, boxes);
  }
}

//------------------------------------------------------------------------------
int ChildBVH::BuildNode(
  std::vector<int>& order, int first, int count, const std::vector<double>& boxes)
{
  // The node's box (the union of its elements'), and the extent of their centres.
  double box[6];
  double centres[6];
  for (int j = 0; j < count; ++j)
  {
    const double* b = boxes.data() + 6 * order[static_cast<size_t>(first + j)];
    const double c[6] = { 0.5 * (b[0] + b[1]), 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]),
      0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]), 0.5 * (b[4] + b[5]) };
    if (j == 0)
    {
      std::copy(b, b + 6, box);
      std::copy(c, c + 6, centres);
    }
    else
    {
      MergeBox(box, b);
      MergeBox(centres, c);
    }
  }
  std::vector<float> padded;
  PushCullingBox(padded, true, box);
  const int index = static_cast<int>(this->Nodes.size());
  this->Nodes.push_back({ glm::vec3(padded[0], padded[1], padded[2]),
    glm::vec3(padded[3], padded[4], padded[5]), first, -count });
  if (count <= LeafSize)
  {
    return index;
  }
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (centres[2 * a + 1] - centres[2 * a] > centres[2 * axis + 1] - centres[2 * axis])
    {
      axis = a;
    }
  }
  const int half = count / 2;
  auto centre = [&](int i) { return boxes[6 * i + 2 * axis] + boxes[6 * i + 2 * axis + 1]; };
  // Ties broken by index: the same boxes always give the same tree.
  std::nth_element(order.begin() + first, order.begin() + first + half,
    order.begin() + first + count,
    [&](int a, int b) { return centre(a) < centre(b) || (centre(a) == centre(b) && a < b); });
  this->BuildNode(order, first, half, boxes);
  const int right = this->BuildNode(order, first + half, count - half, boxes);
  this->Nodes[static_cast<size_t>(index)].Link = right;
  this->Nodes[static_cast<size_t>(index)].Info = axis;
  return index;
}

//------------------------------------------------------------------------------
void ChildBVH::PackNodes(std::vector<float>& texels) const
{
  texels.reserve(texels.size() + 8 * this->Nodes.size());
  for (const Node& n : this->Nodes)
  {
    texels.insert(texels.end(),
      { n.Center.x, n.Center.y, n.Center.z, static_cast<float>(n.Link), n.Half.x, n.Half.y,
        n.Half.z, static_cast<float>(n.Info) });
  }
}

//------------------------------------------------------------------------------
std::string ChildBVH::WriteGLSL(const std::string& name, const std::string& sampler, int stride,
  const std::string& elementBody) const
{
  const int n = this->GetNumberOfElements();
  std::string body;
  for (int t = 0; t < stride; ++t)
  {
    const std::string k = std::to_string(t);
    body += "  vec4 t" + k + " = " + name + "At(at + " + k + ");\n";
  }
  body += elementBody;
  const std::pair<std::string, std::string> tokens[] = {
    { "//SDF::RunElement::Impl", body },
    { "SDFRUN_DATA", sampler },
    { "SDFRUN_NODES", std::to_string(CountNodes(n)) },
    { "SDFRUN_DEPTH", std::to_string(std::max(CountDepth(n), 1)) },
    { "SDFRUN_LEAF", std::to_string(LeafSize) },
    { "SDFRUN_ELEMENTS", std::to_string(2 * CountNodes(n)) },
    { "SDFRUN_STRIDE", std::to_string(stride) },
    { "SDFRUN", name },
  };
  // The template's header comment stays in the file.
  std::string source = sdfChildBVH;
  source.erase(0, source.find("vec4 SDFRUNAt"));
  for (const auto& token : tokens)
  {
    for (size_t at = source.find(token.first); at != std::string::npos;
         at = source.find(token.first, at + token.second.size()))
    {
      source.replace(at, token.first.size(), token.second);
    }
  }
  return source;
}
}
