"""Sphere tracing against marching cubes on one scene, from Python: for each resolution,
the mesh's triangle count, memory, meshing time and distance error against the exact SDF,
and how far its rendering is from the sphere-traced one (same camera and lights).

    PYTHONPATH=<build>/lib/python3/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/Python/compare_with_marching_cubes.py [SCENE.json] [--resolutions 32,64,128] \\
        [--out compare.csv]

The command-line tool does the same with a side-by-side PNG and a plot:
`sdftrace compare [SCENE.json] --resolutions ... --out-dir DIR`.
"""
import argparse
import os
import sys
import time

from vtkmodules.vtkRenderingCore import (vtkPolyDataMapper, vtkRenderWindow, vtkRenderer,
                                         vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkInteractionStyle  # noqa: F401

import sdftrace


def grab(win):
    """The window's pixels as a flat list of RGB bytes."""
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.ReadFrontBufferOff()
    w2i.Update()
    scalars = w2i.GetOutput().GetPointData().GetScalars()
    return [scalars.GetValue(i) for i in range(scalars.GetNumberOfValues())]


def frame_ms(win, frames=3):
    win.Render()  # shaders and buffers are built on the first frame
    t0 = time.perf_counter()
    for _ in range(frames):
        win.Render()
    return 1000.0 * (time.perf_counter() - t0) / frames


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", help="scene JSON (default: the embedded scene)")
    parser.add_argument("--resolutions", default="32,64,128")
    parser.add_argument("--size", type=int, nargs=2, default=[200, 200])
    parser.add_argument("--out", default="compare.csv")
    args = parser.parse_args()
    resolutions = [int(r) for r in args.resolutions.split(",")]

    ren = vtkRenderer()
    win = vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    importer = sdftrace.vtkSDFSceneImporter()
    if args.scene:
        importer.SetFileName(args.scene)
    else:
        importer.SetScene(sdftrace.vtkSDFDefaultScene.CreateScene())
    importer.SetRenderWindow(win)
    # The error (which names the file) is reported once, below, not also by VTK.
    importer.AddObserver("ErrorEvent", lambda caller, event: None)
    importer.Read()
    if importer.GetLastError():
        sys.exit("cannot import the scene: %s" % importer.GetLastError())
    win.SetSize(*args.size)
    sdf = importer.GetScene().GetSDF()
    actor = importer.GetSDFActor()
    sdf_mapper = actor.GetMapper()
    # A VTK mesh gets neither soft shadows nor ambient occlusion: compare like with like.
    sdf_mapper.SetShadows(False)
    sdf_mapper.SetAmbientOcclusion(False)
    sdf_mapper.SetColoringModeToSolid()
    ren.ResetCameraClippingRange()
    traced_ms = frame_ms(win)
    traced = grab(win)

    rows = ["resolution,triangles,mesh_kib,meshing_ms,max_error,rms_error,traced_frame_ms,"
            "mesh_frame_ms,mean_image_difference"]
    print("sphere traced: %.1f ms per %dx%d frame" % (traced_ms, args.size[0], args.size[1]))
    for n in resolutions:
        mesher = sdftrace.vtkSDFMesher()
        mesher.SetSDF(sdf)
        mesher.SetSampleDimensions(n, n, n)
        mesher.SparseOn()
        t0 = time.perf_counter()
        mesher.Update()
        meshing_ms = 1000.0 * (time.perf_counter() - t0)
        mesh = mesher.GetOutput()
        if mesh.GetNumberOfPolys() == 0:
            sys.exit("the %d^3 mesh is empty" % n)

        accuracy = sdftrace.vtkSDFMeshAccuracy()
        accuracy.SetInputData(mesh)
        accuracy.SetSDF(sdf)
        accuracy.Update()

        mesh_mapper = vtkPolyDataMapper()
        mesh_mapper.SetInputData(mesh)
        mesh_mapper.ScalarVisibilityOff()
        actor.SetMapper(mesh_mapper)  # same actor: same property, lights and camera
        ren.ResetCameraClippingRange()
        mesh_ms = frame_ms(win)
        image = grab(win)
        actor.SetMapper(sdf_mapper)
        difference = sum(abs(a - b) for a, b in zip(traced, image)) / (255.0 * len(image))

        rows.append("%d,%d,%d,%.3f,%.6g,%.6g,%.3f,%.3f,%.6g" % (
            n, mesh.GetNumberOfPolys(), mesh.GetActualMemorySize(), meshing_ms,
            accuracy.GetMaxDistanceError(), accuracy.GetRMSDistanceError(), traced_ms, mesh_ms,
            difference))
        print("%d^3: %d triangles, %.1f ms to mesh, max error %.4g, RMS error %.4g, "
              "frame %.1f ms, image difference %.4f" % (
                  n, mesh.GetNumberOfPolys(), meshing_ms, accuracy.GetMaxDistanceError(),
                  accuracy.GetRMSDistanceError(), mesh_ms, difference))

    # Written under a temporary name and renamed: never a half-written table.
    temporary = args.out + ".tmp%d" % os.getpid()
    with open(temporary, "w") as f:
        f.write("\n".join(rows) + "\n")
    os.replace(temporary, args.out)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
