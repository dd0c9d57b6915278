"""Drives Examples/Python/interactive_balls.py the way its window does: timer events step
the balls and the SDF's time together (bit for bit a direct run of the filter, CPU path),
space pauses, r resets, d drops balls, and the frame shows the balls and the SDF. Then its
command line runs headless."""
import importlib.util
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkUnsignedCharArray

import sdftrace

example = sys.argv[1]
spec = importlib.util.spec_from_file_location("interactive_balls", example)
balls_example = importlib.util.module_from_spec(spec)
spec.loader.exec_module(balls_example)

W, H, N, DROP = 320, 240, 200, 50
app = balls_example.BallsApp(offscreen=True, gpu=False, balls=N, drop_count=DROP, size=(W, H))


def timer(n):
    for _ in range(n):
        app.interactor.InvokeEvent(vtkCommand.TimerEvent)


def press(key):
    app.interactor.SetKeyCode(key)
    app.interactor.InvokeEvent(vtkCommand.CharEvent)


def state(balls_filter):
    out = balls_filter.GetOutput()
    return (vtk_to_numpy(out.GetPoints().GetData()).copy(),
            vtk_to_numpy(out.GetPointData().GetArray("Velocity")).copy())


def reference(steps):
    direct = sdftrace.vtkSDFParticleFilter()
    app.configure_filter(direct, N)
    assert direct.UpdateTimeStep(steps * direct.GetTimeStep())
    return state(direct)


def same(a, b):
    return all(np.array_equal(x, y) for x, y in zip(a, b))


def frame():
    app.window.Render()
    data = vtkUnsignedCharArray()
    app.window.GetPixelData(0, 0, W - 1, H - 1, 0, data, 0)
    return vtk_to_numpy(data).reshape(-1, 3).copy()


dt = app.filter.GetTimeStep()
t0 = app.importer.GetSDFMapper().GetTime()
assert t0 == app.scene_time == 0.5, t0
seeds = state(app.filter)

# Timer events: N steps of the filter, the SDF's time N * dt on.
timer(10)
assert app.step == 10 and app.filter.GetCurrentStep() == 10, (app.step, app.filter.GetCurrentStep())
assert abs(app.importer.GetSDFMapper().GetTime() - (t0 + 10 * dt)) < 1e-12
assert same(state(app.filter), reference(10)), "timer steps differ from a direct run"

# Space pauses and resumes.
press(" ")
paused = state(app.filter)
timer(3)
assert app.step == 10 and same(state(app.filter), paused), app.step
press(" ")
timer(2)
assert app.step == 12 and same(state(app.filter), reference(12)), app.step

# r: back to the first balls and the scene's time; the camera is left alone.
camera = app.importer.GetRenderer().GetActiveCamera()
x = camera.GetPosition()[0] + 100.0
camera.SetPosition(x, camera.GetPosition()[1], camera.GetPosition()[2])
press("r")
assert app.step == 0 and app.importer.GetSDFMapper().GetTime() == t0
assert same(state(app.filter), seeds), "reset did not return to the seeds"
assert camera.GetPosition()[0] == x, "the interactor style reset the camera"

# d: DROP more balls, the others unchanged, all going on.
timer(30)
before = state(app.filter)
press("d")
after = state(app.filter)
assert len(after[0]) == N + DROP, len(after[0])
assert np.array_equal(after[0][:N], before[0]) and np.array_equal(after[1][:N], before[1])
assert (after[0][N:, 1] >= 22.0).all()
timer(2)
assert app.step == 32 and app.filter.GetOutput().GetNumberOfPoints() == N + DROP

# The frame shows the balls and the SDF.
everything = frame()
app.ball_actor.VisibilityOff()
no_balls = frame()
app.ball_actor.VisibilityOn()
app.importer.GetSDFActor().VisibilityOff()
no_sdf = frame()
app.importer.GetSDFActor().VisibilityOn()
balls_pixels = int((everything != no_balls).any(axis=1).sum())
sdf_pixels = int((everything != no_sdf).any(axis=1).sum())
assert balls_pixels > 50, balls_pixels
assert sdf_pixels > 1000, sdf_pixels
assert app.error == "", app.error

# The command line, headless.
run = subprocess.run([sys.executable, example, "--offscreen", "--cpu", "--steps", "5",
                      "--balls", "100"], capture_output=True, text=True, check=True)
assert "interactive_balls: 5 steps, 100 balls" in run.stdout, run.stdout
bad = subprocess.run([sys.executable, example, "--balls", "0"], capture_output=True, text=True)
assert bad.returncode != 0 and "--balls must be positive" in bad.stderr, bad.stderr
print("interactive example: %d ball pixels, %d SDF pixels" % (balls_pixels, sdf_pixels))
