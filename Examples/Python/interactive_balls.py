"""The physics-then-render loop in a window: a vtkRenderWindowInteractor timer advances
vtkSDFParticleFilter one step and the default scene's time by the same step, then renders
the balls (sphere impostors, which write their depth) and the sphere-traced SDF together.
Keys: space pause/resume, r reset, d drop more balls, q quit.

    PYTHONPATH=<build>/lib/python3/dist-packages /usr/bin/python3 \
        Examples/Python/interactive_balls.py [--offscreen] [--steps N] [--cpu] [--balls N] [--png out.png]

With --steps N it fires N timer events itself, writes the PNG if asked and exits (that is
how Testing/Python/test_interactive_example.py runs it under Xvfb). The same program in C++:
Examples/Cxx/SDFBallsApp.cxx.
"""
import argparse
import sys

from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkRenderWindow,
                                         vtkRenderWindowInteractor, vtkWindowToImageFilter)
from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLSphereMapper
import vtkmodules.vtkInteractionStyle  # noqa: F401

import sdftrace

GROUND_HEIGHT = -20.5   # the default scene's ground prop, not part of its SDF
STEPS_PER_RUN = 3600    # steps the filter advertises; then it is re-seeded from its output
EMITTER_BOX = (-8.0, 8.0, 22.0, 30.0, -8.0, 8.0)


class BallsApp:
    """Balls falling into the default scene, one step and one render per timer event."""

    def __init__(self, offscreen=False, gpu=True, balls=2000, drop_count=500, size=(800, 600)):
        self.gpu, self.balls, self.drop_count = gpu, balls, drop_count
        self.step = 0          # steps since the start or the last reset
        self.base_step = 0     # the step at which the filter's current seeds start
        self.drops = 0
        self.paused = False
        self.error = ""
        self.scene = sdftrace.vtkSDFDefaultScene.CreateScene()
        self.scene_time = self.scene.GetTime()
        # The filter's own copy of the tree: it sets the time of the tree it steps on.
        self.collider_scene = sdftrace.vtkSDFDefaultScene.CreateScene()

        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1 if offscreen else 0)
        self.importer = sdftrace.vtkSDFSceneImporter()
        self.importer.SetScene(self.scene)
        self.importer.SetRenderWindow(self.window)
        self.importer.AddObserver("ErrorEvent", lambda caller, event: None)  # reported below
        self.importer.Read()
        if self.importer.GetLastError():
            raise RuntimeError("could not import the scene: " + self.importer.GetLastError())
        self.window.SetSize(*size)
        self.window.SetWindowName("SDFTrace balls (space: pause, r: reset, d: drop)")

        self.filter = sdftrace.vtkSDFParticleFilter()
        self.configure_filter(self.filter, balls)
        self.filter.SetRenderWindow(self.window)   # one OpenGL context for physics and drawing
        mapper = vtkOpenGLSphereMapper()
        mapper.SetInputConnection(self.filter.GetOutputPort())
        mapper.SetScaleArray("Radius")
        mapper.ScalarVisibilityOff()
        self.ball_actor = vtkActor()
        self.ball_actor.SetMapper(mapper)
        self.ball_actor.GetProperty().SetColor(0.85, 0.88, 0.95)
        self.ball_actor.GetProperty().SetSpecular(0.4)
        self.importer.GetRenderer().AddActor(self.ball_actor)

        self.interactor = vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.window)
        self.interactor.AddObserver(vtkCommand.TimerEvent, self.on_timer)
        # Above the interactor style's priority (0), so that 'r' resets balls, not the camera.
        self.char_tag = self.interactor.AddObserver(vtkCommand.CharEvent, self.on_char, 1.0)
        self.restart(None, 0)

    def configure_filter(self, balls_filter, count):
        """The app's filter settings, for `count` emitted balls (also a reference run's)."""
        ground = sdftrace.vtkSDFPlane()
        ground.SetNormal(0.0, 1.0, 0.0)
        ground.SetOffset(GROUND_HEIGHT)
        collider = sdftrace.vtkSDFBoolean()
        collider.AddChild(self.collider_scene.GetSDF())
        collider.AddChild(ground)
        balls_filter.SetSDF(collider)
        balls_filter.SetUseGPU(self.gpu)
        balls_filter.SetNumberOfParticles(count)
        balls_filter.SetEmitterBounds(*EMITTER_BOX)
        balls_filter.SetRadiusRange(0.15, 0.25)
        balls_filter.SetRestitution(0.5)
        balls_filter.SetFriction(0.3)
        balls_filter.SetNumberOfTimeSteps(STEPS_PER_RUN)
        balls_filter.SetCheckpointInterval(0)   # the app only steps forward
        balls_filter.SetSDFTimeOffset(self.scene_time)

    def sdf_time(self):
        return self.scene_time + self.step * self.filter.GetTimeStep()

    def advance_filter(self):
        if self.step - self.base_step >= STEPS_PER_RUN:
            state = vtkPolyData()
            state.DeepCopy(self.filter.GetOutput())
            self.restart(state, self.step)
        local = self.step - self.base_step
        if not self.filter.UpdateTimeStep(local * self.filter.GetTimeStep()):
            self.error = "the particle filter failed at step %d" % self.step

    def restart(self, seeds, step):
        """Starts the filter again from seeds (None: its emitter) at app step `step`."""
        self.base_step = self.step = step
        self.filter.SetSeedsData(seeds)
        self.filter.SetSDFTimeOffset(self.scene_time + step * self.filter.GetTimeStep())
        self.filter.Reset()
        self.advance_filter()
        self.importer.UpdateTimeStep(self.sdf_time())

    def tick(self):
        """One timer event: unless paused, one step of balls and SDF; then a render."""
        if not self.paused:
            self.step += 1
            self.advance_filter()
            self.importer.UpdateTimeStep(self.sdf_time())
        self.importer.GetRenderer().ResetCameraClippingRange()
        self.window.Render()

    def reset(self):
        self.restart(None, 0)

    def drop(self):
        """drop_count more balls from the emitter box; the others go on where they are."""
        emitter = sdftrace.vtkSDFParticleFilter()   # its step 0 places them clear of the SDF
        self.configure_filter(emitter, self.drop_count)
        emitter.SetUseGPU(False)
        self.drops += 1
        emitter.SetRandomSeed(1000 + self.drops)
        emitter.SetSDFTimeOffset(self.sdf_time())
        emitter.UpdateTimeStep(0.0)
        append = vtkAppendPolyData()
        append.AddInputData(self.filter.GetOutput())
        append.AddInputData(emitter.GetOutput())
        append.Update()
        seeds = vtkPolyData()
        seeds.DeepCopy(append.GetOutput())
        self.restart(seeds, self.step)

    def on_timer(self, caller, event):
        self.tick()

    def on_char(self, caller, event):
        key = caller.GetKeyCode()
        actions = {" ": self.toggle_pause, "r": self.reset, "R": self.reset,
                   "d": self.drop, "D": self.drop}
        if key not in actions:
            return   # q, Escape and the rest: the interactor style's
        actions[key]()
        self.interactor.GetCommand(self.char_tag).AbortFlagOn()
        self.window.Render()

    def toggle_pause(self):
        self.paused = not self.paused

    def start(self):
        self.interactor.Initialize()
        self.interactor.CreateRepeatingTimer(16)
        self.tick()
        self.interactor.Start()


def write_png(window, path):
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(path)
    writer.Write()


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--offscreen", action="store_true")
    parser.add_argument("--steps", type=int, default=-1,
                        help="fire this many timer events and exit (default: run the window)")
    parser.add_argument("--cpu", action="store_true", help="the CPU reference path")
    parser.add_argument("--balls", type=int, default=2000)
    parser.add_argument("--png", help="write the last frame here (with --steps)")
    args = parser.parse_args(argv)
    if args.balls < 1:
        parser.error("--balls must be positive")
    app = BallsApp(offscreen=args.offscreen, gpu=not args.cpu, balls=args.balls)
    if args.steps < 0:
        app.start()
        return 0
    for _ in range(args.steps):
        app.interactor.InvokeEvent(vtkCommand.TimerEvent)
    if app.error:
        print("interactive_balls: " + app.error, file=sys.stderr)
        return 1
    if args.png:
        write_png(app.window, args.png)
    print("interactive_balls: %d steps, %d balls, SDF time %g"
          % (app.step, app.filter.GetOutput().GetNumberOfPoints(), app.sdf_time()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
