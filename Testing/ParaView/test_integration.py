"""pvbatch: the SDF Surface representation as a citizen of ParaView's render view.

- Selection (SelectSurfaceCells / SelectSurfacePoints, what "Select Cells On" and
  "Select Points On" run): a torus seen from above, a mesh ball below its hole. A pick on
  the ring selects the SDF, a pick in the hole the ball behind it (the tracer's pixels,
  not the proxy box), a cell pick beside both nothing; the ball's picked point lies on
  its sphere.
- Translucency under ParaView's depth peeling: a flat red SDF ball of opacity 0.5 before a
  flat blue plane of opacity 0.5, over black, is the closed-form composite of its two
  layers and the plane's at the centre, as the same scene with a mesh ball is.
- Eye-dome lighting (the RenderViewWithEDL view): an SDF ball's frame matches a fine mesh
  ball's, and differs from the plain render view's (the pass reads the traced depth).
- Multisampling (MultiSamples 8): the SDF ball's silhouette is blended as the mesh's is.

Run by CTest (Testing/ParaView/CMakeLists.txt) under Xvfb.
"""
import os
import sys

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview.simple import (CreateView, Delete, Plane, Render,  # noqa: E402
                             SaveScreenshot, Show, Sphere)
from paraview.vtk import vtkCollection  # noqa: E402

args = T.parse_args()
T.load_plugin(args.plugin)
from paraview.simple import SDFSphere, SDFTorus  # noqa: E402

SIZE = [160, 160]


def view_of(kind="RenderView"):
    view = CreateView(kind)
    view.ViewSize = SIZE
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    return view


def look(view, position, up, scale):
    """A parallel camera toward the origin (paraview.simple resets the first render's)."""
    Render(view)
    view.CameraPosition = position
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = up
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale
    Render(view)


def frame(view, name):
    path = os.path.join(args.out, name + ".png")
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return T.read_png(path)


def flat(display, rgb, opacity=1.0):
    display.AmbientColor = rgb
    display.DiffuseColor = rgb
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.Specular = 0.0
    display.Opacity = opacity


def show_sdf(source, view):
    display = Show(source, view)
    display.SetRepresentationType("SDF Surface")
    return display


def display_point(view, world):
    ren = view.GetRenderer()
    ren.SetWorldPoint(world[0], world[1], world[2], 1.0)
    ren.WorldToDisplay()
    d = ren.GetDisplayPoint()
    return int(round(d[0])), int(round(d[1]))


def selected_inputs(view, x, y, points):
    """The XML names of the sources whose representations a one-pixel pick selects."""
    reps, sources = vtkCollection(), vtkCollection()
    region = [x, y, x, y]
    if points:
        view.SelectSurfacePoints(region, reps, sources, 0)
    else:
        view.SelectSurfaceCells(region, reps, sources, 0)
    names = []
    for i in range(reps.GetNumberOfItems()):
        rep = reps.GetItemAsObject(i)
        names.append(rep.GetProperty("Input").GetProxy(0).GetXMLName())
    return sorted(names)


def check_selection():
    view = view_of()
    torus = SDFTorus(Center=[0, 0, 0], MajorRadius=1.0, MinorRadius=0.3)
    show_sdf(torus, view)
    ball = Sphere(Center=[0, -3, 0], Radius=0.5, ThetaResolution=48, PhiResolution=48)
    Show(ball, view)
    look(view, [0.0, 6.0, 0.0], [0.0, 0.0, -1.0], 1.6)
    frame(view, "paraview-select")
    picks = {"ring": (1.0, 0.3, 0.0), "hole": (0.0, 0.0, 0.0), "beside": (1.5, 0.0, 1.5)}
    expected = {"ring": ["SDFTorus"], "hole": ["SphereSource"], "beside": []}
    for points in (False, True):
        for name, world in picks.items():
            if points and name == "beside":
                continue  # a point pick searches ParaView's picking radius around the pixel
            x, y = display_point(view, world)
            got = selected_inputs(view, x, y, points)
            print("select %s at %s (%d, %d): %s" % ("points" if points else "cells", name, x, y,
                                                    got))
            T.check(got == expected[name], "a %s pick on the %s selected %s, not %s"
                    % ("point" if points else "cell", name, got, expected[name]))
    # The ball's point under the hole, as ParaView's point tools compute it.
    x, y = display_point(view, (0.0, 0.0, 0.0))
    world, normal = [0.0] * 3, [0.0] * 3
    T.check(view.SMProxy.ConvertDisplayToPointOnSurface([x, y], world, normal, False),
            "no point on the surface under the hole")
    r = numpy.linalg.norm(numpy.array(world) - numpy.array([0.0, -3.0, 0.0]))
    print("point under the hole: %s, %.4f from the ball's centre" % (world, r))
    T.check(abs(r - 0.5) < 5e-3, "the point under the hole %s is not on the ball" % world)
    Delete(view)


def composite_centre(ball_source, sdf):
    view = view_of()
    view.DepthPeeling = 1
    display = show_sdf(ball_source, view) if sdf else Show(ball_source, view)
    flat(display, [1.0, 0.0, 0.0], 0.5)
    plane = Plane(Origin=[-2, -2, -1.5], Point1=[2, -2, -1.5], Point2=[-2, 2, -1.5])
    flat(Show(plane, view), [0.0, 0.0, 1.0], 0.5)
    look(view, [0.0, 0.0, 6.0], [0.0, 1.0, 0.0], 1.5)
    img = frame(view, "paraview-translucent-%s" % ("sdf" if sdf else "mesh"))
    Delete(view)
    return img[SIZE[1] // 2, SIZE[0] // 2]


def check_translucency():
    # Front and back of the ball (red, 0.5 each), then the plane (blue, 0.5), over black.
    expected = numpy.array([0.5 + 0.25, 0.0, 0.125]) * 255
    sdf = composite_centre(SDFSphere(Center=[0, 0, 0], Radius=0.8), True)
    mesh = composite_centre(
        Sphere(Center=[0, 0, 0], Radius=0.8, ThetaResolution=96, PhiResolution=96), False)
    print("translucent centre: SDF %s, mesh %s, closed form %s" % (sdf, mesh, expected))
    T.check(numpy.abs(sdf - expected).max() <= 4, "SDF composite %s, not %s" % (sdf, expected))
    T.check(numpy.abs(mesh - expected).max() <= 4, "mesh composite %s, not %s" % (mesh, expected))


def ball_frame(kind, sdf, name, samples=0):
    view = view_of(kind)
    view.MultiSamples = samples
    if sdf:
        display = show_sdf(SDFSphere(Center=[0, 0, 0], Radius=0.8), view)
    else:
        display = Show(Sphere(Center=[0, 0, 0], Radius=0.8, ThetaResolution=128,
                              PhiResolution=128), view)
    display.AmbientColor = [0.9, 0.9, 0.9]
    display.DiffuseColor = [0.9, 0.9, 0.9]
    plane = Plane(Origin=[-2, -2, -1.0], Point1=[2, -2, -1.0], Point2=[-2, 2, -1.0])
    Show(plane, view)
    look(view, [0.0, 0.0, 6.0], [0.0, 1.0, 0.0], 1.5)
    img = frame(view, name)
    Delete(view)
    return img


def check_edl():
    sdf = ball_frame("RenderViewWithEDL", True, "paraview-edl-sdf")
    mesh = ball_frame("RenderViewWithEDL", False, "paraview-edl-mesh")
    plain = ball_frame("RenderView", True, "paraview-plain-sdf")
    mean, frac = T.image_difference(sdf, mesh)
    print("EDL: SDF vs mesh ball mean %.3f, %.4f of pixels off" % (mean, frac))
    T.check(mean < 1.5 and frac < 0.01, "EDL frames of the SDF and mesh balls differ")
    mean_plain, _ = T.image_difference(sdf, plain)
    print("EDL vs plain view (SDF ball): mean %.3f" % mean_plain)
    T.check(mean_plain > 2.0 * max(mean, 0.5), "EDL changes nothing on the SDF ball")


def check_multisampling():
    one = ball_frame("RenderView", True, "paraview-msaa0-sdf", 0)
    sdf = ball_frame("RenderView", True, "paraview-msaa8-sdf", 8)
    mesh = ball_frame("RenderView", False, "paraview-msaa8-mesh", 8)
    mean, frac = T.image_difference(sdf, mesh)
    print("MultiSamples 8: SDF vs mesh ball mean %.3f, %.4f of pixels off" % (mean, frac))
    T.check(mean < 1.5 and frac < 0.01, "multisampled SDF and mesh balls differ")
    m1, _ = T.image_difference(one, mesh)
    print("one sample per pixel vs the multisampled mesh ball: mean %.3f" % m1)
    T.check(m1 > 2.0 * mean, "one sample per pixel matches the multisampled mesh as well")


check_selection()
check_translucency()
check_edl()
check_multisampling()
print("OK")
