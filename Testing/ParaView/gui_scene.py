"""The scene of the GUI test (sdftrace.paraview.gui), built in whichever ParaView runs
this file: the test scene (paraview_scene.json) as SDF Surface beside a mesh sphere that
cuts into it, with the reference camera and headlight of sdf_pv_test.

Run as `paraview --script=gui_scene.py --exit` with SDFTRACE_GUI_RUN=1 and
SDFTRACE_GUI_PLUGIN, SDFTRACE_GUI_SCENE, SDFTRACE_GUI_TESTS (this folder) and
SDFTRACE_GUI_OUT set (RunParaViewGUI.cmake does): the GUI
saves gui.png and gui.pvsm into SDFTRACE_GUI_OUT, then the animation and view times
with the default scene added (gui-time.txt), then writes gui-done.txt. test_gui.py
imports build() to make the same scene under pvbatch.
"""
import os
import sys


def build(plugin, scene_file):
    """Loads the plugin and builds the scene in the active view; returns the view."""
    import sdf_pv_test as T
    T.load_plugin(plugin)
    from paraview import simple
    view = simple.GetActiveViewOrCreate("RenderView")
    T.setup_view(view)
    scene = simple.SDFScene(FileName=scene_file)
    T.show_sdf(scene, view)
    mesh = simple.Sphere(Center=[0.0, 0.0, 1.1], Radius=0.5, ThetaResolution=48,
                         PhiResolution=48)
    display = simple.Show(mesh, view)
    display.DiffuseColor = [0.9, 0.3, 0.3]
    display.AmbientColor = [0.9, 0.3, 0.3]
    simple.SetActiveView(view)
    return view


def run_in_gui():
    out = os.environ["SDFTRACE_GUI_OUT"]
    sys.path.insert(0, os.environ["SDFTRACE_GUI_TESTS"])
    import sdf_pv_test as T
    from paraview import simple
    view = build(os.environ["SDFTRACE_GUI_PLUGIN"], os.environ["SDFTRACE_GUI_SCENE"])
    T.render_to(view, os.path.join(out, "gui.png"))
    simple.SaveState(os.path.join(out, "gui.pvsm"))
    # The default scene (time 0.5) alone in the GUI: the animation updated from the data
    # starts at the scene's time. (The test scene's range starts at 0: it goes first.)
    for source in list(simple.GetSources().values()):
        simple.Delete(source)
    default = simple.SDFScene()
    simple.Show(default, view)
    simple.GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    simple.Render(view)
    with open(os.path.join(out, "gui-time.txt"), "w") as f:
        f.write("%r %r\n" % (simple.GetAnimationScene().AnimationTime, view.ViewTime))
    with open(os.path.join(out, "gui-done.txt"), "w") as f:
        f.write("plugin %s\n" % os.environ["SDFTRACE_GUI_PLUGIN"])


if os.environ.get("SDFTRACE_GUI_RUN") == "1":
    run_in_gui()
