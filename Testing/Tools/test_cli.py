"""Tests of `sdftrace render`: outputs, their agreement, and every kind of bad input."""
import os
import shutil
import stat
import subprocess
import sys
import unittest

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


def read_depth(path):
    r = vtkXMLImageDataReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    return vtk_to_numpy(img.GetPointData().GetArray("Depth")).reshape(h, w)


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
        # Where nothing was drawn the image shows the scene's background colour.
        bg = rgb[~covered]  # both images start at the bottom row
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
        png = os.path.join(OUT, "csg.png")
        vti = os.path.join(OUT, "csg.vti")
        res = run("render", os.path.join(SCENES, "csg.json"), "--parallel", "--size", "96", "96",
                  "--out", png, "--depth", vti)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertGreater((read_depth(vti) < 1.0).mean(), 0.05)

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


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]], verbosity=2)
