// sdfChildBVH.glsl -- SDFTrace template of a union's data-driven run of primitives.
//
// Filled by sdftrace::ChildBVH (Core/vtkSDFChildBVH.cxx), once per run, by replacing the
// tokens: SDFRUN (the run's function prefix), SDFRUN_DATA (its sampler2D of RGBA32F
// texels, laid out by ChildBVH::Pack), SDFRUN_NODES (the number of BVH nodes, which
// bounds the loop), SDFRUN_DEPTH (the tree's depth, the stack's size), SDFRUN_LEAF (the
// most elements per leaf), SDFRUN_ELEMENTS (the first element texel) and SDFRUN_STRIDE
// (texels per element); the RunElement tag below becomes the element's call, which reads
// its packed values from t0, t1, ... and sets its colour.
// Not shared with C++: the C++ traversal is ChildBVH::Min and ChildBVH::Nearest.
//
// Node n is texels 2n (box centre, link) and 2n + 1 (box half sizes, info): info >= 0 is
// an inner node split on axis info, whose children are n + 1 and link; info < 0 is a
// leaf of -info elements from element link on. A node is opened only where its box may
// hold a value below the best so far (sdfBoxNearer), its child on the point's side of
// the split first; each node is visited at most once, so SDFRUN_NODES iterations suffice.

vec4 SDFRUNAt(int i)
{
  return texelFetch(SDFRUN_DATA, ivec2(i & 1023, i >> 10), 0);
}

float SDFRUNe(vec3 p, int e, out vec3 color)
{
  int at = SDFRUN_ELEMENTS + e * SDFRUN_STRIDE;
//SDF::RunElement::Impl
}

// The run's value folded into best.x by min and, with colour on, the colour of the
// element that gave it into best.yzw (unchanged where no element is nearer).
vec4 SDFRUNfold(vec3 p, vec4 best, bool withColor)
{
  int stack[SDFRUN_DEPTH];
  int top = 0;
  int node = 0;
  for (int it = 0; it < SDFRUN_NODES; ++it)
  {
    vec4 a = SDFRUNAt(2 * node);
    vec4 b = SDFRUNAt(2 * node + 1);
    if (sdfBoxNearer(p, a.xyz, b.xyz, best.x))
    {
      int link = int(a.w);
      int info = int(b.w);
      if (info >= 0)
      {
        bool leftFirst = p[info] < a[info];
        stack[top] = leftFirst ? link : node + 1;
        ++top;
        node = leftFirst ? node + 1 : link;
        continue;
      }
      for (int k = 0; k < SDFRUN_LEAF; ++k)
      {
        if (k < -info)
        {
          vec3 color;
          float v = SDFRUNe(p, link + k, color);
          if (v < best.x)
          {
            best = withColor ? vec4(v, color) : vec4(v, best.yzw);
          }
        }
      }
    }
    if (top == 0)
    {
      break;
    }
    --top;
    node = stack[top];
  }
  return best;
}

float SDFRUN(vec3 p, float d)
{
  return SDFRUNfold(p, vec4(d, 0.0f, 0.0f, 0.0f), false).x;
}

vec4 SDFRUNc(vec3 p, vec4 d)
{
  return SDFRUNfold(p, d, true);
}
