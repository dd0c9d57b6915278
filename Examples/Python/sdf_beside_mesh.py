"""A sphere-traced SDF scene beside an ordinary VTK mesh, rendered offscreen to a PNG.

    PYTHONPATH=<build>/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Examples/Python/sdf_beside_mesh.py out.png
"""
import sys

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkInteractionStyle  # noqa: F401

import sdftrace

out = sys.argv[1] if len(sys.argv) > 1 else "sdf_beside_mesh.png"

# A sphere smoothly joined to a twisted column, coloured per node.
ball = sdftrace.vtkSDFSphere()
ball.SetRadius(1.0)
ball.SetColor(0.9, 0.3, 0.2)
column = sdftrace.vtkSDFRoundedBox()
column.SetSize(0.3, 1.6, 0.3)
column.SetRadius(0.1)
column.SetColor(0.2, 0.5, 0.9)
twist = sdftrace.vtkSDFTwist()
twist.SetRate(1.2)
twist.SetInput(column)
scene = sdftrace.vtkSDFSmoothBoolean()
scene.SetRadius(0.3)
scene.AddChild(ball)
scene.AddChild(twist)

mapper = sdftrace.vtkSDFMapper()
mapper.SetSDF(scene)
mapper.SetColoringModeToNodes()
mapper.AmbientOcclusionOn()
actor = vtkActor()
actor.SetMapper(mapper)

mesh = vtkSphereSource()
mesh.SetCenter(1.1, 0.3, 0.0)
mesh.SetRadius(0.45)
mesh.SetThetaResolution(48)
mesh.SetPhiResolution(48)
mesh_mapper = vtkPolyDataMapper()
mesh_mapper.SetInputConnection(mesh.GetOutputPort())
mesh_actor = vtkActor()
mesh_actor.SetMapper(mesh_mapper)

ren = vtkRenderer()
ren.AddActor(actor)
ren.AddActor(mesh_actor)
ren.SetBackground(0.15, 0.16, 0.2)
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.AddRenderer(ren)
win.SetSize(400, 300)
ren.ResetCamera()
ren.GetActiveCamera().Elevation(15)
ren.ResetCameraClippingRange()
win.Render()

grab = vtkWindowToImageFilter()
grab.SetInput(win)
writer = vtkPNGWriter()
writer.SetInputConnection(grab.GetOutputPort())
writer.SetFileName(out)
writer.Write()
print("wrote", out)
