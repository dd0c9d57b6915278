"""pvbatch: a state file (.pvsm) with SDF proxies (a scene source, a primitive, the
combine and transform filters, the SDF Surface representation and its settings)
reloads into a fresh session and renders the same frame."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview.simple import (CreateView, GetActiveView, GetRepresentation, GetSources,  # noqa: E402
                             Hide, LoadState, ResetSession, SaveState)

args = T.parse_args()
T.load_plugin(args.plugin)
from paraview.simple import SDFCombine, SDFScene, SDFTorus, SDFTransform  # noqa: E402

scene = SDFScene(FileName=args.scene)
torus = SDFTorus(Center=[0, 0, 0], MajorRadius=1.3, MinorRadius=0.15)
joined = SDFCombine(Input=[scene, torus], Operation="Union")
tilted = SDFTransform(Input=joined, Operation="Rotate", RotationAxis=[1, 0, 0],
                      RotationAngle=20)
view = CreateView("RenderView")
T.setup_view(view)
display = T.show_sdf(tilted, view)
display.SDFMaximumSteps = 200
before = os.path.join(args.out, "paraview-state-before.png")
T.render_to(view, before)
T.compare_baseline("ParaViewSDFState", before, args.baselines)

state = os.path.join(args.out, "sdf-state.pvsm")
SaveState(state)
T.check(os.path.exists(state), "no state written")
text = open(state).read()
T.check('type="SDFScene"' in text and 'type="SDFTransform"' in text,
        "the state lacks the SDF proxies")

ResetSession()
T.load_plugin(args.plugin)  # the session was reset; the plugin's proxies stay defined
LoadState(state)
names = sorted(k[0] for k in GetSources().keys())
print("sources after reload: %s" % names)
T.check(len(names) == 4, "reloaded %d sources" % len(names))
view = GetActiveView()
T.check(view is not None, "no view after reload")
tilted = [s for (n, _), s in GetSources().items() if s.GetXMLName() == "SDFTransform"][0]
rep = GetRepresentation(tilted, view)
T.check(rep.Representation == "SDF Surface", "representation after reload: %s"
        % rep.Representation)
T.check(rep.SDFMaximumSteps == 200, "SDFMaximumSteps after reload: %s" % rep.SDFMaximumSteps)
after = os.path.join(args.out, "paraview-state-after.png")
view.ViewSize = list(T.SIZE)
T.render_to(view, after)
T.compare("state reloaded", after, before, 0.5, 0.002)
print("OK")
