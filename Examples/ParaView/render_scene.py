# pvbatch Examples/ParaView/render_scene.py PLUGIN OUT.png [SCENE.json]
import sys
from paraview.simple import *

LoadPlugin(sys.argv[1], remote=False, ns=globals())
scene = SDFScene(FileName=sys.argv[3]) if len(sys.argv) > 3 else SDFScene()
view = CreateView("RenderView")
view.ViewSize = [800, 600]
display = Show(scene, view)
display.SetRepresentationType("SDF Surface")
display.SDFColoring = "Nodes"
ball = Sphere(Center=[7.6, 0.0, 0.0], Radius=2.5, ThetaResolution=48, PhiResolution=48)
Show(ball, view)
Render(view)
view.CameraPosition = [55.0, 22.0, 77.0]
view.CameraFocalPoint = [0.0, -1.0, 0.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
SaveScreenshot(sys.argv[2], view, ImageResolution=[800, 600])
