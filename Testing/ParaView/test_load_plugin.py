"""pvpython: the plugin loads, its sources and filters are proxies with the expected
properties, the SDF Surface representation type is offered for polydata and for
unstructured grids and is the default for the SDF sources, and a bad scene file is an error, not a crash."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview.simple import Show, CreateView, servermanager  # noqa: E402
from paraview import simple  # noqa: E402

args = T.parse_args()
T.load_plugin(args.plugin)

for name in ("SDFScene", "SDFSphere", "SDFBox", "SDFRoundedBox", "SDFTorus", "SDFCapsule",
             "SDFCappedCylinder", "SDFCylinder", "SDFHexPrism", "SDFCone", "SDFEllipsoid", "SDFPlane",
             "SDFCombine", "SDFTransform", "SDFSceneProps"):
    T.check(hasattr(simple, name), "paraview.simple has no %s after LoadPlugin" % name)

# The primitives' sources are generated from their declarations: a primitive's
# parameters are its properties, and the base proxy adds the colour.
hexagon = simple.SDFHexPrism(Center=[1, 0, 0], Radius=0.5, HalfHeight=2.0)
for prop in ("Center", "Radius", "HalfHeight", "ProxyBounds", "UseColor", "NodeColor"):
    T.check(prop in hexagon.ListProperties(), "SDF Hex Prism has no property " + prop)
hexagon.UpdatePipeline()
hexagon_data = servermanager.Fetch(hexagon)
hexagon_text = hexagon_data.GetFieldData().GetAbstractArray("SDF").GetValue(0)
T.check('"hexPrism"' in hexagon_text and '"radius": 0.5' in hexagon_text
        and '"halfHeight": 2' in hexagon_text, "hexPrism SDF: " + hexagon_text)
# The box of the prism: corners on +-X at 2 r / sqrt(3), flat sides at +-r in Z.
expected = (1 - 0.5773503, 1 + 0.5773503, -2, 2, -0.5, 0.5)
T.check(all(abs(a - b) < 1e-5 for a, b in zip(hexagon_data.GetBounds(), expected)),
        "hexPrism bounds: %s" % (hexagon_data.GetBounds(),))

scene = simple.SDFScene(FileName=args.scene)
for prop in ("FileName", "SceneText", "AnimationTimeRange", "NumberOfTimeSteps",
             "TimestepValues", "TimeRange", "ProxyBounds"):
    T.check(prop in scene.ListProperties(), "SDF Scene has no property " + prop)
scene.NumberOfTimeSteps = 5
scene.UpdatePipelineInformation()
T.check(len(scene.TimestepValues) == 5, "time steps: %s" % list(scene.TimestepValues))
scene.UpdatePipeline(0.0)
text = servermanager.Fetch(scene).GetFieldData().GetAbstractArray("SDF").GetValue(0)
T.check('"type": "difference"' in text, "unexpected SDF: " + text[:100])

view = CreateView("RenderView")
display = Show(scene, view)
T.check("SDF Surface" in display.Representation.Available,
        "representation types: %s" % display.Representation.Available)
# The sources' hint makes the traced surface the default, not the proxy box.
T.check(display.Representation == "SDF Surface", "default representation: %s"
        % display.Representation)

# An unstructured grid carrying the SDF field is offered the type too.
grid = simple.AppendDatasets(Input=scene)
gd = Show(grid, view)
T.check("SDF Surface" in gd.Representation.Available,
        "unstructured grid representation types: %s" % gd.Representation.Available)

# A missing file: an error reported by the source, an empty output, no crash.
bad = simple.SDFScene(FileName="/nonexistent/scene.json")
bad.UpdatePipeline()
T.check(bad.GetDataInformation().GetNumberOfPoints() == 0, "a missing file gave points")
print("OK")
