"""Shared by the pvbatch/pvpython tests of the SDFTrace plugin: arguments, the pipeline
of the reference scene, and image comparison (with baselines and with the frames of the
plain VTK path, `sdftrace render`).

Works under pvbatch and pvpython (ParaView's Python), which import paraview.simple and
vtkmodules; nothing here depends on the sdftrace Python package.
"""
import argparse
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.util.numpy_support import vtk_to_numpy

import numpy


def _hold_display():
    """Keeps one X connection open for the whole test. Xvfb started without -noreset
    (xvfb-run's default) resets when its last client leaves, which happens inside one
    pvbatch when ParaView closes its windows (ResetSession, a new view) and breaks the
    next window; the held connection prevents that."""
    if not os.environ.get("DISPLAY"):
        return None
    try:
        import ctypes
        x11 = ctypes.CDLL("libX11.so.6")
        x11.XOpenDisplay.restype = ctypes.c_void_p
        x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
        return x11.XOpenDisplay(None)
    except OSError:
        return None


_DISPLAY = _hold_display()

# The camera and look of Testing/ParaView/paraview_scene.json, which `sdftrace render`
# renders through the VTK path; the ParaView pipeline below must match it.
SIZE = (200, 200)
CAMERA_POSITION = (3.5, 2.8, 4.5)
CAMERA_FOCAL_POINT = (0.0, 0.0, 0.0)
CAMERA_VIEW_UP = (0.0, 1.0, 0.0)
CAMERA_VIEW_ANGLE = 30.0
BACKGROUND = (0.1, 0.1, 0.15)


def parse_args():
    p = argparse.ArgumentParser()
    p.add_argument("--plugin", required=True, help="the plugin library (SDFTrace.so)")
    p.add_argument("--scene", help="the test scene JSON")
    p.add_argument("--baselines", help="folder of baseline images")
    p.add_argument("--reference", action="append", default=[],
                   help="frame of the VTK path, NAME=PATH (may repeat)")
    p.add_argument("--out", help="folder for the rendered frames")
    args, _ = p.parse_known_args()
    args.reference = dict(r.split("=", 1) for r in args.reference)
    return args


def load_plugin(path):
    from paraview.simple import LoadPlugin
    # remote=False: pvbatch and pvpython run the server manager in this process. The
    # new proxy functions (SDFScene, ...) go into paraview.simple's namespace.
    LoadPlugin(path, remote=False)


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    a = vtk_to_numpy(img.GetPointData().GetScalars())
    return a.reshape(h, w, -1)[:, :, :3].astype(numpy.int32)


def image_difference(a, b):
    """(mean absolute difference per channel, fraction of pixels off by more than 32)."""
    if a.shape != b.shape:
        return float("inf"), 1.0
    d = numpy.abs(a - b)
    return float(d.mean()), float((d.max(axis=2) > 32).mean())


def compare(name, image, expected, mean_tol, frac_tol):
    """Fails (exit 1) when image differs from expected beyond the tolerances."""
    a = read_png(image)
    b = read_png(expected)
    mean, frac = image_difference(a, b)
    print("%s: mean difference %.3f (tolerance %.3f), %.4f of pixels off (tolerance %.4f)"
          % (name, mean, mean_tol, frac, frac_tol))
    if not (mean <= mean_tol and frac <= frac_tol):
        fail("%s: %s differs from %s" % (name, image, expected))


def compare_baseline(name, image, baselines, mean_tol=0.5, frac_tol=0.002):
    """Compares with baselines/name.png; a missing baseline fails unless
    SDFTRACE_UPDATE_BASELINES=1, which (re)writes it."""
    path = os.path.join(baselines, name + ".png")
    if os.environ.get("SDFTRACE_UPDATE_BASELINES") == "1":
        import shutil
        shutil.copyfile(image, path)
        print("%s: baseline written to %s" % (name, path))
        return
    if not os.path.exists(path):
        fail("%s: missing baseline %s (set SDFTRACE_UPDATE_BASELINES=1 to create it)"
             % (name, path))
    compare(name + " vs baseline", image, path, mean_tol, frac_tol)


def fail(msg):
    print("FAIL: " + msg)
    sys.stdout.flush()
    sys.exit(1)


def check(cond, msg):
    if not cond:
        fail(msg)


def setup_view(view):
    """The reference scene's view: size, camera, background, one headlight."""
    from paraview.simple import AddLight
    view.ViewSize = list(SIZE)
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = list(BACKGROUND)
    view.UseLight = 0  # no light kit: the scene has a headlight only
    light = AddLight(view=view)
    light.Coords = "Headlight"
    light.Intensity = 1.0
    apply_camera(view)


def apply_camera(view):
    """The scene's camera. paraview.simple resets the camera on a view's first render,
    so render_to() applies it again before each render."""
    view.CameraPosition = list(CAMERA_POSITION)
    view.CameraFocalPoint = list(CAMERA_FOCAL_POINT)
    view.CameraViewUp = list(CAMERA_VIEW_UP)
    view.CameraViewAngle = CAMERA_VIEW_ANGLE
    view.CameraParallelProjection = 0


def show_sdf(source, view):
    """Shows source with the SDF Surface representation and the scene's material."""
    from paraview.simple import Show
    display = Show(source, view)
    display.SetRepresentationType("SDF Surface")
    display.AmbientColor = [1, 1, 1]
    display.DiffuseColor = [1, 1, 1]
    display.Ambient = 0.1
    display.Diffuse = 0.9
    display.Specular = 0.4
    display.SpecularPower = 40
    display.SDFColoring = "Nodes"
    return display


def render_to(view, path):
    from paraview.simple import Render, SaveScreenshot
    Render(view)
    apply_camera(view)
    Render(view)
    SaveScreenshot(path, view, ImageResolution=list(SIZE), TransparentBackground=0)
    check(os.path.exists(path), "no screenshot written to " + path)
