// Wide scenes: a union whose spheres are a data-driven run (vtkSDFFoldNode: a BVH over
// a data texture) renders what the plain emission (one function per child) renders, in
// solid and per-node colours, with soft shadows and ambient occlusion; vtkSDFPicker picks
// the same point; 10,000 spheres compile and render, where the traced depth agrees with
// the CPU tracer (SDFCPUTracer.h). TestSDFMapperDepth checks a 200-sphere run against
// the CPU reference as every other scene.
#include "SDFCPUTracer.h"
#include "SDFRenderTestUtilities.h"

#include "vtkSDFPicker.h"

namespace
{
using namespace sdftest;

using SDFMapperWideScenes = RenderTest;

// Spheres in the comparisons with the plain emission, whose compile time grows faster
// than the number of children (llvmpipe here: about 19 s of CPU for 100 spheres,
// minutes for 200), while the run's does not grow; 48 spheres make a BVH four levels deep.
constexpr int PlainSpheres = 48;

/** n per-node coloured spheres in [-1, 1]^3; threshold 0 is the plain emission. */
vtkSmartPointer<vtkSDFBoolean> Cloud(int n, int threshold)
{
  auto u = SphereCloud(n, 0.25, threshold);
  // Radii grown so that the spheres overlap and fill a good part of the view.
  const double grow = 2.0 * std::cbrt(200.0 / n);
  for (int i = 0; i < u->GetNumberOfChildren(); ++i)
  {
    u->GetChild(i)->SetParameter("radius", grow * u->GetChild(i)->GetParameter("radius"));
    u->GetChild(i)->SetColor(0.3 + 0.1 * (i % 7), 0.3 + 0.1 * (i % 5), 0.3 + 0.2 * (i % 3));
  }
  return u;
}

struct Shot
{
  RGBImage Image;
  std::vector<float> Depth;
};

Shot Render(vtkSDFNode* sdf, int coloring, bool shading, int size = 200)
{
  SDFView view(sdf, size);
  vtkRenderWindow* win = view.Window;
  vtkRenderer* ren = view.Renderer;
  view.Mapper->SetColoringMode(coloring);
  view.Mapper->SetShadows(shading);
  view.Mapper->SetAmbientOcclusion(shading);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(25.0);
  ren->GetActiveCamera()->Elevation(15.0);
  ren->ResetCameraClippingRange();
  win->Render();
  return { GrabRGB(win), GrabDepth(win) };
}

void ExpectSameImage(int coloring, bool shading, const std::string& name)
{
  auto run = Cloud(PlainSpheres, 16);
  auto plain = Cloud(PlainSpheres, 0);
  ASSERT_EQ(run->GetNumberOfDataDrivenChildren(), PlainSpheres);
  ASSERT_EQ(plain->GetNumberOfDataDrivenChildren(), 0);
  const Shot a = Render(run, coloring, shading);
  const Shot b = Render(plain, coloring, shading);
  WritePNG(a.Image, "SDFMapperWideScenes_" + name + "_run");
  WritePNG(b.Image, "SDFMapperWideScenes_" + name + "_plain");
  size_t hits = 0;
  for (float d : b.Depth)
  {
    hits += d < 1.0f ? 1 : 0;
  }
  EXPECT_GT(hits, b.Depth.size() / 10) << "the spheres fill a good part of the view";
  const ImageDiff d = Compare(a.Image, b.Image, 2);
  EXPECT_LE(d.FractionAbove(), 1e-3) << d;
  EXPECT_LE(d.InteriorMax, 2) << d;
  EXPECT_LE(CoverageDifference(a.Image, b.Image), a.Depth.size() / 1000);
}
}

TEST_F(SDFMapperWideScenes, RunRendersAsThePlainEmission)
{
  ExpectSameImage(vtkSDFMapper::SOLID, false, "Solid");
}

TEST_F(SDFMapperWideScenes, RunColoursAsThePlainEmission)
{
  ExpectSameImage(vtkSDFMapper::NODES, false, "Nodes");
}

TEST_F(SDFMapperWideScenes, RunShadowsAndOccludesAsThePlainEmission)
{
  ExpectSameImage(vtkSDFMapper::SOLID, true, "Shading");
}

//------------------------------------------------------------------------------
TEST_F(SDFMapperWideScenes, PickerHitsTheSameSphere)
{
  auto run = Cloud(PlainSpheres, 16);
  auto plain = Cloud(PlainSpheres, 0);
  double picked[2][3];
  vtkSDFNode* leaves[2];
  int index = 0;
  int pixel[2] = { -1, -1 };
  for (vtkSDFBoolean* u : { run.Get(), plain.Get() })
  {
    auto win = MakeWindow(200, 200);
    auto ren = AddRenderer(win);
    ren->AddActor(SDFActor(u));
    ren->ResetCamera();
    win->Render();
    // The hit pixel nearest the centre (the same in both windows: the same camera).
    if (index == 0)
    {
      const std::vector<float> depth = GrabDepth(win);
      double nearest = 1e30;
      for (int j = 0; j < 200; ++j)
      {
        for (int i = 0; i < 200; ++i)
        {
          const double r = (i - 100.0) * (i - 100.0) + (j - 100.0) * (j - 100.0);
          if (depth[static_cast<size_t>(j) * 200 + i] < 1.0f && r < nearest)
          {
            nearest = r;
            pixel[0] = i;
            pixel[1] = j;
          }
        }
      }
      ASSERT_GE(pixel[0], 0);
    }
    vtkNew<vtkSDFPicker> picker;
    ASSERT_EQ(picker->Pick(pixel[0] + 0.5, pixel[1] + 0.5, 0.0, ren), 1);
    std::copy(picker->GetPickPosition(), picker->GetPickPosition() + 3, picked[index]);
    leaves[index] = picker->GetLeafNode();
    ++index;
  }
  ASSERT_NE(leaves[0], nullptr);
  // The same child index in both trees: the same sphere.
  int first = -1, second = -1;
  for (int i = 0; i < run->GetNumberOfChildren(); ++i)
  {
    first = run->GetChild(i) == leaves[0] ? i : first;
    second = plain->GetChild(i) == leaves[1] ? i : second;
  }
  EXPECT_GE(first, 0);
  EXPECT_EQ(first, second);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(picked[0][k], picked[1][k]) << k;
  }
}

//------------------------------------------------------------------------------
// 10,000 spheres (whose plain emission does not compile in minutes) compile and render;
// the depth agrees with the CPU trace mirroring the shader, which evaluates the same BVH.
TEST_F(SDFMapperWideScenes, TenThousandSpheresRender)
{
  auto cloud = SphereCloud(10000, 0.25, 16);
  ASSERT_EQ(cloud->GetNumberOfDataDrivenChildren(), 10000);
  auto win = MakeWindow(64, 64);
  auto ren = AddRenderer(win);
  vtkSDFMapper* mapper = nullptr;
  auto actor = SDFActor(cloud, &mapper);
  ren->AddActor(actor);
  ren->ResetCamera();
  ren->GetActiveCamera()->Azimuth(30.0);
  ren->ResetCameraClippingRange();
  win->Render();
  WritePNG(GrabRGB(win), "SDFMapperWideScenes_TenThousand");
  const std::vector<float> gpu = GrabDepth(win);
  CPUTraceOptions opts;
  opts.MaximumSteps = mapper->GetMaximumSteps();
  opts.PixelTolerance = mapper->GetPixelTolerance();
  const CPUTraceImage cpu = SDFCPUTracer::Trace(cloud, ren, actor->GetMatrix(), opts);
  size_t hits = 0, agree = 0;
  for (size_t i = 0; i < gpu.size(); ++i)
  {
    const bool g = gpu[i] < 1.0f;
    const bool c = cpu.Depth[i] < 1.0f;
    hits += g ? 1 : 0;
    agree += (g == c && (!g || std::abs(gpu[i] - cpu.Depth[i]) < 1e-4f)) ? 1 : 0;
  }
  EXPECT_GT(hits, gpu.size() / 4);
  EXPECT_GE(static_cast<double>(agree) / gpu.size(), 0.995) << agree << " of " << gpu.size();
}
