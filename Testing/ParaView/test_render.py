"""pvbatch: the SDF Scene source shown with the SDF Surface representation renders the
same frame as the VTK path (`sdftrace render` of the same scene file) and as the
baseline; the animation time drives the SDF's expressions; the SDF filters work in a
ParaView pipeline; and an SDF draws into ParaView's depth buffer beside a mesh.

Under MPI (mpiexec -np N pvbatch ... --mpi) the frame composited by IceT from the ranks'
slabs must equal the baseline of the single-rank frame.

Run by CTest (Testing/ParaView/CMakeLists.txt) under Xvfb.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview.simple import (CreateView, Delete, GetAnimationScene, GetTimeKeeper,  # noqa: E402
                             Hide, Render, Show, Sphere, servermanager)

args = T.parse_args()
mpi = "--mpi" in sys.argv
T.load_plugin(args.plugin)
from paraview.simple import SDFCombine, SDFScene, SDFSphere, SDFTransform  # noqa: E402

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
print("ranks: %d" % ranks)
if mpi:
    T.check(ranks > 1, "--mpi given but pvbatch runs on %d rank(s)" % ranks)

out = args.out
scene = SDFScene(FileName=args.scene)
scene.UpdatePipeline(0.0)
info = scene.GetDataInformation()
# 8 corners per piece: one box on one rank, one slab per rank under MPI.
T.check(info.GetNumberOfPoints() == 8 * ranks,
        "SDF Scene output has %d points on %d rank(s)" % (info.GetNumberOfPoints(), ranks))
T.check(list(scene.GetProperty("TimeRange")) == [0.0, 6.283185307179586],
        "time range advertised: %s" % list(scene.GetProperty("TimeRange")))

view = CreateView("RenderView")
T.setup_view(view)
display = T.show_sdf(scene, view)

# 1. Time 0: the baseline and the VTK path.
suffix = "-mpi" if mpi else ""
frame0 = os.path.join(out, "paraview-sdf-t0%s.png" % suffix)
T.render_to(view, frame0)
T.compare_baseline("ParaViewSDFScene", frame0, args.baselines)
if "t0" in args.reference:
    # Two renderers of one SDF with one camera and light: only edge pixels may differ.
    T.compare("ParaView vs VTK path (t=0)", frame0, args.reference["t0"], 1.0, 0.01)

# 2. The animation drives the time: the sphere of the scene has radius 1.35+0.1*sin(t).
animation = GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
T.check(abs(animation.EndTime - 6.283185307179586) < 1e-9,
        "animation end time %s" % animation.EndTime)
animation.AnimationTime = 1.5
T.check(abs(GetTimeKeeper().Time - 1.5) < 1e-12, "time keeper did not follow the animation")
T.check(abs(view.ViewTime - 1.5) < 1e-12, "view time %s" % view.ViewTime)
frame1 = os.path.join(out, "paraview-sdf-t1.5%s.png" % suffix)
T.render_to(view, frame1)
if not mpi:
    data = servermanager.Fetch(scene)
    t = data.GetFieldData().GetArray("SDFTime").GetValue(0)
    T.check(abs(t - 1.5) < 1e-12, "SDFTime of the delivered data is %s, not 1.5" % t)
mean, _ = T.image_difference(T.read_png(frame0), T.read_png(frame1))
T.check(mean > 0.5, "the frame at t=1.5 equals the frame at t=0 (mean difference %.3f)" % mean)
if "t1.5" in args.reference:
    T.compare("ParaView vs VTK path (t=1.5)", frame1, args.reference["t1.5"], 1.0, 0.01)

# The constants compiled into the shader: the same frames, and the animated radius still
# follows the time (it stays a uniform).
display.SDFInlineConstants = 1
frame1i = os.path.join(out, "paraview-sdf-t1.5-inline%s.png" % suffix)
T.render_to(view, frame1i)
T.compare("inline constants vs uniforms (t=1.5)", frame1i, frame1, 0.5, 0.005)
animation.AnimationTime = 0.0
frame0i = os.path.join(out, "paraview-sdf-t0-inline%s.png" % suffix)
T.render_to(view, frame0i)
T.compare("inline constants vs uniforms (t=0)", frame0i, frame0, 0.5, 0.005)
display.SDFInlineConstants = 0

if not mpi:
    # 3. A pipeline of the SDF filters: a sphere smoothly joined to the scene, moved up.
    ball = SDFSphere(Center=[1.2, 0.9, 0.9], Radius=0.45)
    ball.NodeColor = [0.9, 0.8, 0.2]
    ball.UseColor = 1
    joined = SDFCombine(Input=[scene, ball], Operation="Smooth Union", Radius=0.25)
    moved = SDFTransform(Input=joined, Operation="Translate", Translation=[0, -0.2, 0])
    moved.UpdatePipeline(0.0)
    text = servermanager.Fetch(moved).GetFieldData().GetAbstractArray("SDF").GetValue(0)
    T.check('"type": "translate"' in text and '"type": "smoothUnion"' in text,
            "unexpected tree from the SDF filters: " + text[:200])
    Hide(scene, view)
    T.show_sdf(moved, view)
    frame2 = os.path.join(out, "paraview-sdf-filters.png")
    T.render_to(view, frame2)
    T.compare_baseline("ParaViewSDFFilters", frame2, args.baselines)
    Hide(moved, view)
    Show(scene, view)

    # 4. Depth: a mesh sphere through the SDF is cut by it where it is behind, so the
    # frame differs from the mesh alone and from the SDF alone.
    mesh = Sphere(Center=[0.0, 0.0, 1.1], Radius=0.5, ThetaResolution=48, PhiResolution=48)
    md = Show(mesh, view)
    md.DiffuseColor = [0.9, 0.3, 0.3]
    md.AmbientColor = [0.9, 0.3, 0.3]
    frame3 = os.path.join(out, "paraview-sdf-mesh.png")
    T.render_to(view, frame3)
    T.compare_baseline("ParaViewSDFMesh", frame3, args.baselines)
    # The tracer writes gl_FragDepth: an SDF pixel in front of the mesh stays SDF grey, a
    # mesh pixel in front of the SDF stays red; red appears at all.
    img = T.read_png(frame3)
    red = (img[:, :, 0] > 120) & (img[:, :, 1] < 90) & (img[:, :, 2] < 90)
    T.check(red.sum() > 200, "the mesh sphere is hidden (%d red pixels)" % red.sum())
    Delete(md)

print("OK")
