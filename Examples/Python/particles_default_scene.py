"""Balls dropped into the default scene: simulated on the GPU by
vtkSDFParticleFilter in the window that renders them, drawn as sphere impostors next to the
sphere-traced scene, one PNG every second of simulated time.

    PYTHONPATH=<build>/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \
        Examples/Python/particles_default_scene.py [OUT_DIR] [--cpu]
"""
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLSphereMapper
import vtkmodules.vtkInteractionStyle  # noqa: F401

import sdftrace

args = [a for a in sys.argv[1:] if not a.startswith("--")]
out_dir = args[0] if args else "particles-example"
use_gpu = "--cpu" not in sys.argv
os.makedirs(out_dir, exist_ok=True)

scene = sdftrace.vtkSDFDefaultScene.CreateScene()

# The scene's ground is a polydata prop, not part of its SDF: the balls collide with the
# SDF joined to a half-space at the ground's height.
ground = sdftrace.vtkSDFPlane()
ground.SetNormal(0.0, 1.0, 0.0)
ground.SetOffset(-20.5)
collider = sdftrace.vtkSDFBoolean()
collider.AddChild(scene.GetSDF())
collider.AddChild(ground)

ren = vtkRenderer()
win = vtkRenderWindow()
win.SetOffScreenRendering(1)
win.AddRenderer(ren)
importer = sdftrace.vtkSDFSceneImporter()   # the scene's actors, lights and camera
importer.SetScene(scene)
importer.SetRenderWindow(win)
importer.AddObserver("ErrorEvent", lambda caller, event: None)  # reported once, below
importer.Read()
if importer.GetLastError():
    sys.exit("could not import the scene: " + importer.GetLastError())
win.SetSize(640, 480)

balls = sdftrace.vtkSDFParticleFilter()
balls.SetSDF(collider)
balls.SetUseGPU(use_gpu)
balls.SetRenderWindow(win)        # one OpenGL context for simulating and drawing
balls.SetNumberOfParticles(5000)
balls.SetEmitterBounds(-8.0, 8.0, 22.0, 30.0, -8.0, 8.0)
balls.SetRadiusRange(0.15, 0.25)
balls.SetRestitution(0.5)
balls.SetFriction(0.3)
balls.SetNumberOfTimeSteps(180)   # 3 s at 60 steps per second
balls.SetSDFTimeOffset(scene.GetTime())

mapper = vtkOpenGLSphereMapper()
mapper.SetInputConnection(balls.GetOutputPort())
mapper.SetScaleArray("Radius")
mapper.ScalarVisibilityOff()
actor = vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetColor(0.85, 0.88, 0.95)
actor.GetProperty().SetSpecular(0.4)
ren.AddActor(actor)

t0 = scene.GetTime()
for step in range(0, 181, 60):
    t = step * balls.GetTimeStep()
    if not balls.UpdateTimeStep(t):
        sys.exit("the simulation failed at step %d" % step)
    importer.UpdateTimeStep(t0 + t)   # the SDF's animation follows the balls'
    ren.ResetCameraClippingRange()
    win.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.ReadFrontBufferOff()
    png = vtkPNGWriter()
    png.SetInputConnection(grab.GetOutputPort())
    path = os.path.join(out_dir, "balls_%03d.png" % step)
    png.SetFileName(path)
    png.Write()
    print("wrote %s (t = %.2f s, %d balls)" % (path, t, balls.GetNumberOfBalls()))
