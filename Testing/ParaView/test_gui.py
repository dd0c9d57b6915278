"""pvbatch half of sdftrace.paraview.gui: the frame the ParaView GUI saved (gui.png, by
gui_scene.py under `paraview --script=... --exit`) equals the pvbatch frame of the same
script, the state the GUI saved (gui.pvsm) reloads in pvbatch to the same frame, and the
GUI's animation started at the default scene's time (gui-time.txt).

Both sides render the same pipeline with the same camera and size through the same
mapper; only rasterisation may differ (an edge pixel here and there), hence the
tolerance: mean difference per channel 0.5 levels, 0.5 % of the pixels off by more than
32. A frame that misses the SDF, the mesh or the cut between them differs by far more
(checked: the frame without the mesh differs from the GUI's beyond it).

Run by RunParaViewGUI.cmake after the GUI has run.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import gui_scene  # noqa: E402

from paraview import simple  # noqa: E402

args = T.parse_args()
gui_png = os.path.join(args.out, "gui.png")
gui_state = os.path.join(args.out, "gui.pvsm")
T.check(os.path.exists(gui_png), "the GUI saved no screenshot " + gui_png)
T.check(os.path.exists(gui_state), "the GUI saved no state " + gui_state)
MEAN, FRACTION = 0.5, 0.005

# The GUI's animation, updated from the data after the default scene (time 0.5) was
# added, starts there and the view shows that time.
with open(os.path.join(args.out, "gui-time.txt")) as f:
    times = [float(v) for v in f.read().split()]
print("GUI animation time %s, view time %s" % tuple(times))
T.check(all(abs(t - 0.5) < 1e-12 for t in times), "the GUI shows the default scene at %s" % times)

# 1. The script's pipeline under pvbatch.
view = gui_scene.build(args.plugin, args.scene)
batch_png = os.path.join(args.out, "gui-pvbatch.png")
T.render_to(view, batch_png)
T.compare("GUI vs pvbatch (same script)", gui_png, batch_png, MEAN, FRACTION)

# The comparison sees the mesh: without it the frame is another one.
mesh = simple.FindSource("Sphere1")
T.check(mesh is not None, "no mesh sphere in the pipeline")
simple.Hide(mesh, view)
no_mesh_png = os.path.join(args.out, "gui-pvbatch-no-mesh.png")
T.render_to(view, no_mesh_png)
mean, fraction = T.image_difference(T.read_png(gui_png), T.read_png(no_mesh_png))
print("GUI vs pvbatch without the mesh: mean %.3f, %.4f of pixels off" % (mean, fraction))
T.check(not (mean <= MEAN and fraction <= FRACTION),
        "the comparison does not see the mesh sphere")

# 2. The GUI's state in pvbatch: the same frame.
# The plugin stays loaded across the reset.
simple.ResetSession()
simple.LoadState(gui_state)
views = simple.GetViews()
T.check(len(views) == 1, "the GUI state holds %d views" % len(views))
state_view = views[0]
state_view.ViewSize = list(T.SIZE)
names = sorted(k[0] for k in simple.GetSources())
T.check("Sphere1" in names and any(n.startswith("SDFScene") for n in names),
        "the state's pipeline is %s" % names)
state_png = os.path.join(args.out, "gui-state-pvbatch.png")
T.render_to(state_view, state_png)
T.compare("GUI vs its state reloaded in pvbatch", gui_png, state_png, MEAN, FRACTION)
print("OK")
