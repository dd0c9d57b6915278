"""pvbatch: "SDF Scene" reads a scene as `sdftrace render` does.

- Time: the default scene's "time" (0.5) starts the advertised range and the animation;
  `scene.TimeRange` is a Python attribute; without an animation time set, the view shows
  the scene at 0.5.
- World: sdftrace.show_scene (SDF Scene Props and apply_scene_view) gives the props, the
  camera, the lights and light kit, the background and the material, so the frame equals
  `sdftrace render --shadows soft` of the default scene (ParaView has no shadow maps:
  the reference leaves them out) within a mean of 1 level per channel and 1 % of the
  pixels off by more than 32 (measured: 0.32 and 0.3 %; the same mapper and VTK's light
  code on both sides, a few silhouette pixels differ).
- Each part is needed: the frame without the props, at time 0, or with ParaView's own
  camera and lights differs from the reference beyond that tolerance.
- The OpenVDB reader's output shows as SDF Surface by default.
- Under MPI (mpiexec -np N pvbatch) the props are rank 0's piece only (the other ranks'
  pieces hold no points, so nothing is drawn twice) and the composited frame still
  equals the command line's.
"""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import sdf_pv_mpi as M  # noqa: E402

from paraview import simple  # noqa: E402
from paraview.simple import servermanager  # noqa: E402

args = T.parse_args()
T.load_plugin(args.plugin)
import sdftrace  # noqa: E402

TWO_PI = 2.0 * math.pi
SIZE = [200, 150]  # the default scene's 800 x 600, scaled
MEAN, FRACTION = 1.0, 0.01


def close(a, b):
    return len(a) == len(b) and all(abs(x - y) < 1e-9 for x, y in zip(a, b))


# 1. Time: the range starts at the scene's time and keeps the range's length.
scene = simple.SDFScene()
scene.UpdatePipelineInformation()
T.check(close(list(scene.TimeRange), [0.5, 0.5 + TWO_PI]),
        "scene.TimeRange is %s, not [0.5, 0.5 + 2 pi]" % list(scene.TimeRange))
scene.NumberOfTimeSteps = 5
scene.UpdatePipelineInformation()
steps = list(scene.TimestepValues)
T.check(len(steps) == 5 and close([steps[0], steps[-1]], [0.5, 0.5 + TWO_PI]),
        "time steps %s" % steps)
scene.NumberOfTimeSteps = 0
scene.UseSceneTime = 0
scene.UpdatePipelineInformation()
T.check(close(list(scene.TimeRange), [0.0, TWO_PI]),
        "without the scene's time the range is %s" % list(scene.TimeRange))
scene.UseSceneTime = 1
scene.UpdatePipelineInformation()

animation = simple.GetAnimationScene()
animation.UpdateAnimationUsingDataTimeSteps()
T.check(abs(animation.StartTime - 0.5) < 1e-12, "animation starts at %s" % animation.StartTime)

view = simple.CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
sdf_display, props, props_display = sdftrace.show_scene(scene, view)
simple.Render(view)
T.check(abs(view.ViewTime - 0.5) < 1e-12, "the view shows time %s, not 0.5" % view.ViewTime)
t = servermanager.Fetch(scene).GetFieldData().GetArray("SDFTime").GetValue(0)
T.check(abs(t - 0.5) < 1e-12, "SDFTime of the delivered data is %s, not 0.5" % t)

# 2. The props: the ground and the ball of Examples/scenes/default.json, on rank 0 only.
ranks = M.number_of_ranks()
print("ranks: %d" % ranks)
blocks = servermanager.Fetch(props) if ranks == 1 else servermanager.Fetch(props, 0)
for r in range(1, ranks):
    other = servermanager.Fetch(props, r)
    T.check(other.GetNumberOfPoints() == 0,
            "rank %d's props piece has %d points: the props are drawn twice"
            % (r, other.GetNumberOfPoints()))
T.check(blocks.GetNumberOfBlocks() == 2, "%d prop blocks" % blocks.GetNumberOfBlocks())
ball = blocks.GetBlock(1)
color = [ball.GetFieldData().GetArray("PropColor").GetComponent(0, i) for i in range(3)]
T.check(close(color, [0.85, 0.3, 0.7]), "the ball's colour is %s" % color)

# 3. The frame against the command line's.
reference = args.reference["default"]
frame = os.path.join(args.out, "scene-default.png")


def render(path):
    simple.Render(view)
    simple.SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return T.image_difference(T.read_png(path), T.read_png(reference))


info = sdftrace.apply_scene_view(view, scene, sdf_display)
T.check(info["size"] == [800, 600] and abs(info["time"] - 0.5) < 1e-12 and info["props"] == 2,
        "scene info %s" % info)
T.check(info["skipped"] == ["shadow maps"], "skipped: %s" % info["skipped"])
render(frame)
T.compare("SDF Scene with its world vs sdftrace render", frame, reference, MEAN, FRACTION)


def must_differ(what, path):
    mean, fraction = render(path)
    print("%s: mean %.3f, %.4f of pixels off" % (what, mean, fraction))
    T.check(not (mean <= MEAN and fraction <= FRACTION),
            "%s still matches the reference: the comparison cannot see it" % what)


simple.Hide(props, view)
must_differ("without the props", os.path.join(args.out, "scene-no-props.png"))
simple.Show(props, view)
# The animation clamps its time to its range, which starts at 0.5: set the view's.
view.ViewTime = 0.0
must_differ("at time 0", os.path.join(args.out, "scene-t0.png"))
view.ViewTime = 0.5
view.ResetCamera()
view.UseLight = 1
for light in list(view.AdditionalLights):
    simple.RemoveLight(light)
must_differ("with ParaView's camera and lights", os.path.join(args.out, "scene-pv-view.png"))

# A scene without props gets no props source.
plain = simple.SDFScene(SceneText='{"sdf": {"type": "sphere"}}')
T.check(sdftrace.show_scene(plain, view)[1] is None, "show_scene made props for a scene without")
simple.Hide(plain, view)

# A scene the importer refuses raises its error.
bad = simple.SDFScene(SceneText='{"sdf": {"type": "sphere"}, "camera": {"viewAngle": 200}}')
try:
    sdftrace.apply_scene_view(view, bad)
    T.fail("apply_scene_view accepted a bad camera")
except RuntimeError as e:
    T.check("/camera/viewAngle" in str(e), "unexpected error: %s" % e)

# 4. The OpenVDB reader shows its level set as SDF Surface without being told.
if hasattr(simple, "SDFOpenVDBLevelSetReader"):
    vdb = os.path.join(args.out, "scene-sphere.vdb")
    if os.path.exists(vdb):
        os.remove(vdb)
    simple.SaveData(vdb, proxy=simple.SDFSphere(Radius=1.0), VoxelSize=0.1)
    reader = simple.SDFOpenVDBLevelSetReader(FileName=vdb)
    shown = simple.Show(reader, view)
    T.check(shown.Representation == "SDF Surface",
            "the .vdb reader shows as %s" % shown.Representation)
else:
    print("no OpenVDB in this build: the reader's representation is not checked")
print("OK")
