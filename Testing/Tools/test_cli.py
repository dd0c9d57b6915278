"""Tests of the `sdftrace` binary: `render`'s outputs (the PNG, the depth image with its
eye depth and camera against closed forms), their agreement, and every kind of bad input;
`simulate`'s series times and frames (when this build has it)."""
import json
import math
import os
import re
import shutil
import stat
import subprocess
import sys
import unittest

import numpy as np

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

SDFTRACE, OUT, SCENES = sys.argv[1:4]


def run(*args):
    return subprocess.run([SDFTRACE, *args], capture_output=True, text=True, timeout=240)


def read_png(path):
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)


def read_vti(path):
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def read_depth(path, name="Depth"):
    img = read_vti(path)
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetArray(name)).reshape(h, w)


def field(img, name):
    """A field data array of the depth image as a tuple (None when missing)."""
    a = img.GetFieldData().GetArray(name)
    return None if a is None else a.GetTuple(0)


def write_scene(path, scene):
    with open(path, "w") as f:
        json.dump(scene, f)
    return path


# A sphere off the focal point, seen obliquely: no pixel's answer is trivially on an axis.
SPHERE_CENTER = np.array([0.3, -0.2, 0.1])
SPHERE_RADIUS = 1.0
CAMERA = {"position": [2.0, 1.5, 4.0], "focalPoint": [0.0, 0.0, 0.0], "viewUp": [0.0, 1.0, 0.0],
          "viewAngle": 30.0}


def sphere_scene(camera):
    return {"sdf": {"type": "sphere", "center": SPHERE_CENTER.tolist(), "radius": SPHERE_RADIUS},
            "camera": camera}


def sphere_eye_depth(camera, size, parallel_scale=None):
    """The closed form: each pixel's ray (through its centre) against the sphere. Returns
    the eye depth (distance along the view direction, NaN on a miss) and each ray's
    distance from the sphere's centre."""
    w, h = size
    pos = np.array(camera["position"])
    fwd = np.array(camera["focalPoint"]) - pos
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, camera["viewUp"])
    right /= np.linalg.norm(right)
    up = np.cross(right, fwd)
    i, j = np.meshgrid(np.arange(w), np.arange(h))  # row 0 is the bottom row, as in the image
    x = (2.0 * (i + 0.5) / w - 1.0)[..., None]
    y = (2.0 * (j + 0.5) / h - 1.0)[..., None]
    if parallel_scale is None:
        t = math.tan(math.radians(camera["viewAngle"]) / 2.0)
        origin = np.broadcast_to(pos, (h, w, 3))
        ray = fwd + x * t * (w / h) * right + y * t * up  # unit length along fwd
    else:
        origin = pos + x * parallel_scale * (w / h) * right + y * parallel_scale * up
        ray = np.broadcast_to(fwd, (h, w, 3))
    oc = origin - SPHERE_CENTER
    a = (ray * ray).sum(-1)
    half_b = (oc * ray).sum(-1)
    c = (oc * oc).sum(-1) - SPHERE_RADIUS ** 2
    disc = half_b * half_b - a * c
    with np.errstate(invalid="ignore"):
        depth = np.where(disc > 0.0, (-half_b - np.sqrt(disc)) / a, np.nan)
    miss = np.sqrt(np.maximum(c + SPHERE_RADIUS ** 2 - half_b * half_b / a, 0.0))
    return depth, miss


class RenderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUT, ignore_errors=True)
        os.makedirs(OUT)

    def test_default_scene(self):
        png = os.path.join(OUT, "default.png")
        vti = os.path.join(OUT, "default.vti")
        res = run("render", "--size", "160", "120", "--out", png, "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn(png, res.stdout)
        rgb = read_png(png)
        depth = read_depth(vti)
        self.assertEqual(rgb.shape[:2], (120, 160))
        self.assertEqual(depth.shape, (120, 160))
        # Geometry covers part of the frame, the background the rest.
        covered = depth < 1.0
        self.assertGreater(covered.mean(), 0.2)
        self.assertLess(covered.mean(), 0.95)
        self.assertTrue(((depth >= 0.0) & (depth <= 1.0)).all())
        # Where nothing was drawn the image shows the scene's background colour; the pixels
        # beside a silhouette are blended with it (the window is multisampled).
        near = np.zeros_like(covered)
        padded = np.pad(covered, 1)
        for dj in range(3):
            for di in range(3):
                near |= padded[dj:dj + covered.shape[0], di:di + covered.shape[1]]
        bg = rgb[~near]  # both images start at the bottom row
        self.assertGreater(bg.shape[0], 0.05 * covered.size)
        self.assertLess(bg.std(axis=0).max(), 1.0)

    def test_time_changes_the_twist(self):
        # t = 0: no twist and the blend is half box, half torus; t = 0.4: twisted, and
        # mostly torus. The silhouettes move, so many pixels change colour.
        a = os.path.join(OUT, "t0.png")
        b = os.path.join(OUT, "t1.png")
        for t, path in (("0", a), ("0.4", b)):
            res = run("render", "--size", "96", "72", "--time", t, "--out", path)
            self.assertEqual(res.returncode, 0, res.stderr)
        diff = abs(read_png(a).astype(int) - read_png(b).astype(int)).max(axis=2)
        self.assertGreater((diff > 24).mean(), 0.01)

    def test_scene_file_and_parallel(self):
        # csg.json's camera gives parallelScale 1: --parallel views 2 units high.
        png = os.path.join(OUT, "csg.png")
        vti = os.path.join(OUT, "csg.vti")
        res = run("render", os.path.join(SCENES, "csg.json"), "--parallel", "--size", "96", "96",
                  "--out", png, "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertGreater((read_depth(vti) < 1.0).mean(), 0.05)

    def check_depth_image(self, vti, camera, size, parallel_scale=None):
        img = read_vti(vti)
        self.assertEqual(img.GetDimensions(), (size[0], size[1], 1))
        depth = read_depth(vti)
        eye = read_depth(vti, "EyeDepth")
        self.assertTrue(((depth >= 0.0) & (depth <= 1.0)).all())
        # NaN exactly where nothing was drawn.
        np.testing.assert_array_equal(np.isnan(eye), depth == 1.0)
        expected, miss = sphere_eye_depth(camera, size, parallel_scale)
        # Off the silhouette, hits and misses are the sphere's...
        clear = (miss < 0.95 * SPHERE_RADIUS) | (miss > 1.05 * SPHERE_RADIUS)
        np.testing.assert_array_equal(np.isnan(eye)[clear], np.isnan(expected)[clear])
        # ...and the eye depth is the distance along the view direction to the sphere, at
        # the centre pixel (odd sizes: its ray is the view axis) and at every inner pixel.
        cx, cy = size[0] // 2, size[1] // 2
        self.assertAlmostEqual(float(eye[cy, cx]), expected[cy, cx], delta=1e-4)
        inner = miss < 0.9 * SPHERE_RADIUS
        self.assertGreater(inner.sum(), 100)
        self.assertLess(np.abs(eye - expected)[inner].max(), 1e-3)
        near, far = field(img, "CameraClippingRange")
        self.assertLess(near, np.nanmin(eye))
        self.assertGreater(far, np.nanmax(eye))
        # The camera that rendered it: the scene's.
        self.assertEqual(field(img, "CameraPosition"), tuple(camera["position"]))
        self.assertEqual(field(img, "CameraFocalPoint"), tuple(camera["focalPoint"]))
        self.assertEqual(field(img, "CameraViewUp"), tuple(camera["viewUp"]))
        self.assertEqual(field(img, "CameraViewAngle"), (camera["viewAngle"],))
        self.assertEqual(field(img, "CameraParallelProjection"), (int(parallel_scale is not None),))
        if parallel_scale is not None:
            self.assertAlmostEqual(field(img, "CameraParallelScale")[0], parallel_scale, places=12)
        self.assertEqual(field(img, "WindowSize"), tuple(size))
        return img

    def test_depth_image_perspective(self):
        scene = write_scene(os.path.join(OUT, "sphere.json"), sphere_scene(CAMERA))
        vti = os.path.join(OUT, "sphere-depth.vti")
        res = run("render", scene, "--size", "101", "81", "--out", os.path.join(OUT, "sphere.png"),
                  "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        img = self.check_depth_image(vti, CAMERA, (101, 81))
        # The centre ray is the view axis: it meets the sphere where a closed form says.
        pos = np.array(CAMERA["position"])
        axis = -pos / np.linalg.norm(pos)
        oc = pos - SPHERE_CENTER
        b = float(oc @ axis)
        centre = -b - math.sqrt(b * b - (oc @ oc - SPHERE_RADIUS ** 2))
        self.assertAlmostEqual(float(read_depth(vti, "EyeDepth")[40, 50]), centre, delta=1e-4)
        self.assertEqual(field(img, "CameraParallelProjection"), (0,))

    def test_depth_image_parallel(self):
        camera = dict(CAMERA, parallel=True, parallelScale=1.7)
        scene = write_scene(os.path.join(OUT, "sphere-parallel.json"), sphere_scene(camera))
        vti = os.path.join(OUT, "sphere-parallel-depth.vti")
        res = run("render", scene, "--size", "81", "101", "--out",
                  os.path.join(OUT, "sphere-parallel.png"), "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.check_depth_image(vti, camera, (81, 101), parallel_scale=1.7)

    def test_parallel_uses_the_scenes_scale(self):
        # A perspective camera whose file gives parallelScale: --parallel takes it. The
        # sphere's height in pixels is its diameter over the view height (2 * scale).
        heights = {}
        for scale in (1.5, 3.0):
            camera = dict(CAMERA, parallelScale=scale)
            scene = write_scene(os.path.join(OUT, "scale-%g.json" % scale), sphere_scene(camera))
            vti = os.path.join(OUT, "scale-%g.vti" % scale)
            res = run("render", scene, "--parallel", "--size", "121", "121", "--out",
                      os.path.join(OUT, "scale-%g.png" % scale), "--depth", vti)
            self.assertEqual(res.returncode, 0, res.stderr)
            self.check_depth_image(vti, camera, (121, 121), parallel_scale=scale)
            heights[scale] = (read_depth(vti) < 1.0).any(axis=1).sum()
            self.assertAlmostEqual(heights[scale], 121 * SPHERE_RADIUS / scale, delta=2.5)
        self.assertAlmostEqual(heights[1.5] / heights[3.0], 2.0, delta=0.1)
        # Without one, --parallel frames what the perspective view shows at the focal point.
        scene = write_scene(os.path.join(OUT, "no-scale.json"), sphere_scene(CAMERA))
        vti = os.path.join(OUT, "sphere-derived.vti")
        res = run("render", scene, "--parallel", "--size", "61", "61",
                  "--out", os.path.join(OUT, "sphere-derived.png"), "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        derived = np.linalg.norm(CAMERA["position"]) * math.tan(math.radians(15.0))
        self.check_depth_image(vti, CAMERA, (61, 61), parallel_scale=derived)

    def test_coloring_steps_takes_its_own_range(self):
        # A scene coloured "solid" with scalarRange [0, 1]: --coloring steps must not map
        # every pixel (all take at least one step) to the top of the colour map.
        scene = write_scene(os.path.join(OUT, "solid.json"), {
            "sdf": {"type": "sphere", "radius": 1},
            "coloring": {"mode": "solid", "scalarRange": [0, 1]},
            "camera": {"position": [0, 0, 5], "focalPoint": [0, 0, 0]}})

        def interior_colours(*extra):
            png = os.path.join(OUT, "steps.png")
            vti = os.path.join(OUT, "steps.vti")
            res = run("render", scene, "--size", "80", "80", "--coloring", "steps", "--out", png,
                      "--depth", vti, *extra)
            self.assertEqual(res.returncode, 0, res.stderr)
            covered = read_depth(vti) < 1.0
            inner = covered[1:-1, 1:-1].copy()
            for dj in range(3):
                for di in range(3):
                    inner &= covered[dj:dj + 78, di:di + 78]
            self.assertGreater(inner.sum(), 500)
            return read_png(png)[1:-1, 1:-1, :3][inner].astype(int)

        # The top of VTK's default colour map is pure blue (shaded by the light).
        def top_share(colours):
            return ((colours[:, 0] < 10) & (colours[:, 1] < 10) & (colours[:, 2] > 60)).mean()

        own = interior_colours()
        self.assertLess(top_share(own), 0.5)
        self.assertGreater(top_share(interior_colours("--color-range", "0", "1")), 0.9)
        # --color-range maps the same steps differently.
        narrow = interior_colours("--color-range", "0", "8")
        self.assertGreater(abs(narrow - own).max(axis=1).mean(), 8.0)
        res = run("render", scene, "--color-range", "5", "1", "--out", os.path.join(OUT, "x.png"))
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("--color-range", res.stderr)

    def test_bad_inputs(self):
        bad = os.path.join(OUT, "bad.json")
        with open(bad, "w") as f:
            f.write('{"sdf": {"type": "sphere", "radius": -1}}')
        res = run("render", bad, "--out", os.path.join(OUT, "never.png"))
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("/sdf/radius", res.stderr)
        self.assertFalse(os.path.exists(os.path.join(OUT, "never.png")))

        with open(bad, "w") as f:
            f.write('{"sdf": {"type": "sphere", ')
        res = run("render", bad, "--out", os.path.join(OUT, "never.png"))
        self.assertNotEqual(res.returncode, 0)
        self.assertTrue(res.stderr.strip())

        res = run("render", os.path.join(OUT, "missing.json"))
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("missing.json", res.stderr)

        for args in (("render", "--size", "0", "10"), ("render", "--size", "nan", "10"),
                     ("render", "--time", "x"), ("render", "--frobnicate"), ("paint",)):
            res = run(*args)
            self.assertNotEqual(res.returncode, 0, args)
            self.assertIn("sdftrace:", res.stderr, args)

    def test_unwritable_output_leaves_nothing(self):
        locked = os.path.join(OUT, "locked")
        os.makedirs(locked, exist_ok=True)
        os.chmod(locked, stat.S_IRUSR | stat.S_IXUSR)
        try:
            target = os.path.join(OUT, "no-such-dir", "x.png")
            res = run("render", "--size", "32", "32", "--out", target)
            self.assertNotEqual(res.returncode, 0)
            self.assertIn("cannot write", res.stderr)
            self.assertFalse(os.path.exists(target))
        finally:
            os.chmod(locked, stat.S_IRWXU)


@unittest.skipUnless(re.search(r"^  simulate ", run().stderr, re.M), "no simulate in this build")
class SimulateTest(unittest.TestCase):
    """The binary's series: the .pvd at the SDF's times, PNG frames only with --frames."""

    def simulate(self, name, *args):
        out = os.path.join(OUT, name)
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)
        scene = write_scene(os.path.join(out, "scene.json"),
                            {"sdf": {"type": "sphere", "radius": "1+0.1*t"}, "time": 1.25})
        res = run("simulate", scene, "--count", "30", "--steps", "4", "--dt", "0.05", "--gpu",
                  "off", "--out-dir", out, *args)
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(out, "particles.pvd")) as f:
            times = [float(t) for t in re.findall(r'timestep="([^"]*)"', f.read())]
        # The scene's time plus k steps: the times "SDF Scene" shows in ParaView.
        self.assertEqual(len(times), 5)
        for k, t in enumerate(times):
            self.assertAlmostEqual(t, 1.25 + 0.05 * k, places=12)
        return sorted(f for f in os.listdir(out) if f.endswith(".png"))

    def test_no_frames_unless_asked(self):
        self.assertEqual(self.simulate("simulate-no-frames"), [])

    def test_frames_every_n(self):
        self.assertEqual(self.simulate("simulate-frames", "--frames", "2", "--size", "64", "48"),
                         ["frame_000000.png", "frame_000002.png", "frame_000004.png"])
        rgb = read_png(os.path.join(OUT, "simulate-frames", "frame_000004.png"))
        self.assertEqual(rgb.shape[:2], (48, 64))


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
