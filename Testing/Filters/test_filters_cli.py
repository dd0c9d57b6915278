"""Tests of `sdftrace sample`, `sdftrace mesh` and `sdftrace compare`: outputs, their
agreement, and every kind of bad input (non-zero exit, a message, no crash, no file).

usage: test_filters_cli.py SDFTRACE OUT_DIR SCENES_DIR [unittest arguments, e.g. SampleTest]
"""
import csv
import glob
import os
import shutil
import stat
import subprocess
import sys
import unittest

from vtkmodules.vtkIOGeometry import vtkSTLReader
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

SDFTRACE, OUT, SCENES = sys.argv[1:4]


def run(*args, env=None):
    return subprocess.run([SDFTRACE, *args], capture_output=True, text=True, timeout=240,
                          env=env)


def read(reader_class, path):
    r = reader_class()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def leftovers(directory):
    return glob.glob(os.path.join(directory, "*.tmp*"))


def setUpModule():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)


class SampleTest(unittest.TestCase):
    def test_default_scene(self):
        out = os.path.join(OUT, "default.vti")
        res = run("sample", "--dims", "24", "30", "20", "--out", out)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn(out, res.stdout)
        img = read(vtkXMLImageDataReader, out)
        self.assertEqual(img.GetDimensions(), (24, 30, 20))
        d = vtk_to_numpy(img.GetPointData().GetArray("Distance")).reshape(20, 30, 24)
        # The padded SDF bounds: the grid's faces are outside, some points inside.
        self.assertTrue((d[0] > 0).all() and (d[-1] > 0).all())
        self.assertTrue((d[:, :, 0] > 0).all() and (d[:, :, -1] > 0).all())
        self.assertGreater((d < 0).mean(), 0.01)
        self.assertEqual(leftovers(OUT), [])

    def test_bounds_spacing_band_gradient(self):
        out = os.path.join(OUT, "band.vti")
        res = run("sample", "--bounds", "-8", "8", "-12", "12", "-8", "8", "--spacing", "0.5",
                  "--narrow-band", "1.0", "--gradient", "--time", "0.3", "--out", out)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn("blocks skipped", res.stdout)
        img = read(vtkXMLImageDataReader, out)
        self.assertEqual(img.GetDimensions(), (33, 49, 33))
        self.assertEqual(img.GetOrigin(), (-8.0, -12.0, -8.0))
        self.assertEqual(img.GetSpacing(), (0.5, 0.5, 0.5))
        d = vtk_to_numpy(img.GetPointData().GetArray("Distance"))
        self.assertLessEqual(abs(d).max(), 1.0)
        self.assertTrue((d == 1.0).any() and (d < 0).any())
        g = img.GetPointData().GetArray("Gradient")
        self.assertIsNotNone(g)
        self.assertEqual(g.GetNumberOfComponents(), 3)

    def test_scene_file(self):
        out = os.path.join(OUT, "csg.vti")
        res = run("sample", os.path.join(SCENES, "csg.json"), "--dims", "16", "16", "16",
                  "--out", out)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertEqual(read(vtkXMLImageDataReader, out).GetNumberOfPoints(), 16 ** 3)

    def test_bad_inputs(self):
        out = os.path.join(OUT, "bad.vti")
        cases = [
            (["--dims", "-3", "4", "4"], "--dims"),
            (["--dims", "nan", "4", "4"], "--dims"),
            (["--dims", "4", "4"], "--dims"),
            (["--spacing", "-1"], "--spacing"),
            (["--spacing", "nan"], "--spacing"),
            (["--spacing", "0.5", "--dims", "4", "4", "4"], "not both"),
            (["--bounds", "1", "0", "0", "1", "0", "1"], "empty"),
            (["--bounds", "0", "1", "0", "nan", "0", "1"], "six numbers"),
            (["--narrow-band", "-1"], "--narrow-band"),
            (["--frobnicate"], "unknown"),
            (["--memory-limit", "0"], "--memory-limit"),
        ]
        for args, message in cases:
            with self.subTest(args=args):
                res = run("sample", *args, "--out", out)
                self.assertNotEqual(res.returncode, 0)
                self.assertGreater(res.returncode, 0, "killed by a signal")
                self.assertIn(message, res.stderr)
                self.assertFalse(os.path.exists(out))
        # Missing --out, wrong extension.
        res = run("sample", "--dims", "4", "4", "4")
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("--out", res.stderr)
        res = run("sample", "--out", os.path.join(OUT, "x.png"))
        self.assertNotEqual(res.returncode, 0)
        self.assertIn(".vti", res.stderr)

    def test_too_large_and_memory_limit(self):
        out = os.path.join(OUT, "huge.vti")
        res = run("sample", "--dims", "100000", "100000", "100000", "--out", out)
        self.assertEqual(res.returncode, 1, res.stderr)
        self.assertIn("available physical memory", res.stderr)
        res = run("sample", "--dims", "128", "128", "128", "--memory-limit", "1", "--out", out)
        self.assertEqual(res.returncode, 1, res.stderr)
        self.assertIn("memory limit", res.stderr)
        self.assertFalse(os.path.exists(out))
        self.assertEqual(leftovers(OUT), [])

    def test_bad_scene_files(self):
        out = os.path.join(OUT, "scene.vti")
        res = run("sample", os.path.join(OUT, "missing.json"), "--out", out)
        self.assertEqual(res.returncode, 1)
        self.assertIn("missing.json", res.stderr)
        broken = os.path.join(OUT, "broken.json")
        with open(broken, "w") as f:
            f.write('{"sdf": {"type": "sphere", "radius": -1}}')
        res = run("sample", broken, "--out", out)
        self.assertEqual(res.returncode, 1)
        self.assertIn("radius", res.stderr)
        plane = os.path.join(OUT, "plane.json")
        with open(plane, "w") as f:
            f.write('{"sdf": {"type": "plane"}}')
        res = run("sample", plane, "--dims", "8", "8", "8", "--out", out)
        self.assertEqual(res.returncode, 1)
        self.assertIn("unbounded", res.stderr)
        res = run("sample", plane, "--bounds", "-1", "1", "-1", "1", "-1", "1", "--dims", "8",
                  "8", "8", "--out", out)
        self.assertEqual(res.returncode, 0, res.stderr)

    def test_unwritable_paths_keep_old_files(self):
        res = run("sample", "--dims", "8", "8", "8", "--out",
                  os.path.join(OUT, "no", "such", "dir", "x.vti"))
        self.assertEqual(res.returncode, 1)
        self.assertIn("cannot write", res.stderr)
        # A directory in place of the file.
        res = run("sample", "--dims", "8", "8", "8", "--out", OUT)
        self.assertEqual(res.returncode, 2)  # no .vti extension
        folder = os.path.join(OUT, "folder.vti")
        os.makedirs(folder, exist_ok=True)
        res = run("sample", "--dims", "8", "8", "8", "--out", folder)
        self.assertEqual(res.returncode, 1)
        self.assertIn("cannot write", res.stderr)
        # A failed run leaves an existing output as it was.
        out = os.path.join(OUT, "keep.vti")
        with open(out, "w") as f:
            f.write("old")
        res = run("sample", "--dims", "100000", "100000", "100000", "--out", out)
        self.assertEqual(res.returncode, 1)
        with open(out) as f:
            self.assertEqual(f.read(), "old")
        self.assertEqual(leftovers(OUT), [])

    def test_read_only_directory(self):
        locked = os.path.join(OUT, "locked")
        os.makedirs(locked, exist_ok=True)
        os.chmod(locked, stat.S_IRUSR | stat.S_IXUSR)
        try:
            if os.access(locked, os.W_OK):
                self.skipTest("running as root: permissions are not enforced")
            res = run("sample", "--dims", "8", "8", "8", "--out", os.path.join(locked, "x.vti"))
            self.assertEqual(res.returncode, 1)
            self.assertIn("cannot write", res.stderr)
        finally:
            os.chmod(locked, stat.S_IRWXU)


class MeshTest(unittest.TestCase):
    def test_formats_and_sparse_equals_dense(self):
        counts = {}
        for name, extra in (("dense.vtp", []), ("sparse.vtp", ["--sparse"]),
                            ("mesh.stl", ["--sparse"]), ("mesh.ply", [])):
            out = os.path.join(OUT, name)
            res = run("mesh", "--dims", "48", "48", "48", "--time", "0.4", *extra, "--out", out)
            self.assertEqual(res.returncode, 0, res.stderr)
            self.assertIn("triangles", res.stdout)
            reader = {".vtp": vtkXMLPolyDataReader, ".stl": vtkSTLReader,
                      ".ply": vtkPLYReader}[os.path.splitext(name)[1]]
            mesh = read(reader, out)
            counts[name] = mesh.GetNumberOfPolys()
            self.assertGreater(counts[name], 1000)
        self.assertEqual(counts["dense.vtp"], counts["sparse.vtp"])
        self.assertEqual(counts["dense.vtp"], counts["mesh.stl"])
        self.assertEqual(counts["dense.vtp"], counts["mesh.ply"])
        vtp = read(vtkXMLPolyDataReader, os.path.join(OUT, "sparse.vtp"))
        self.assertIsNotNone(vtp.GetPointData().GetNormals())
        self.assertEqual(leftovers(OUT), [])

    def test_options(self):
        out = os.path.join(OUT, "iso.vtp")
        res = run("mesh", os.path.join(SCENES, "csg.json"), "--spacing", "0.1", "--iso", "0.05",
                  "--no-normals", "--out", out)
        self.assertEqual(res.returncode, 0, res.stderr)
        mesh = read(vtkXMLPolyDataReader, out)
        self.assertGreater(mesh.GetNumberOfPolys(), 100)
        self.assertIsNone(mesh.GetPointData().GetNormals())

    def test_bad_inputs(self):
        out = os.path.join(OUT, "bad.vtp")
        cases = [
            (["--dims", "0", "4", "4"], "--dims", 2),
            (["--iso", "inf"], "--iso", 2),
            (["--spacing", "-0.1"], "--spacing", 2),
            (["--bounds", "0", "0", "0", "1", "0", "1"], "empty", 2),
            (["--dims", "100000", "100000", "100000"], "available physical memory", 1),
            # A surface outside the grid: no triangles is an error, not an empty file.
            (["--bounds", "100", "101", "100", "101", "100", "101", "--dims", "4", "4", "4"],
             "no triangles", 1),
        ]
        for args, message, status in cases:
            with self.subTest(args=args):
                res = run("mesh", *args, "--out", out)
                self.assertEqual(res.returncode, status, res.stderr)
                self.assertIn(message, res.stderr)
                self.assertFalse(os.path.exists(out))
        res = run("mesh", "--out", os.path.join(OUT, "mesh.obj"))
        self.assertEqual(res.returncode, 2)
        self.assertIn(".vtp, .stl or .ply", res.stderr)
        res = run("mesh", "--dims", "8", "8", "8", "--out", "/proc/no/such/mesh.stl")
        self.assertEqual(res.returncode, 1)
        self.assertIn("cannot write", res.stderr)
        self.assertEqual(leftovers(OUT), [])


@unittest.skipUnless(os.environ.get("DISPLAY") or os.environ.get("SDFTRACE_OFFSCREEN"),
                     "compare renders: run under xvfb-run (or a VTK with EGL/OSMesa and "
                     "SDFTRACE_OFFSCREEN=1)")
class CompareTest(unittest.TestCase):
    def test_compare(self):
        out = os.path.join(OUT, "compare")
        res = run("compare", "--resolutions", "16,32", "--size", "96", "72", "--frames", "1",
                  "--out-dir", out)
        self.assertEqual(res.returncode, 0, res.stderr)
        with open(os.path.join(out, "compare.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual([int(r["resolution"]) for r in rows], [16, 32])
        for r in rows:
            self.assertGreater(int(r["triangles"]), 100)
            self.assertGreater(int(r["mesh_bytes"]), 0)
            self.assertGreater(float(r["meshing_ms"]), 0)
            self.assertGreaterEqual(float(r["max_error"]), float(r["rms_error"]))
            self.assertGreater(float(r["traced_frame_ms"]), 0)
            self.assertGreater(float(r["mesh_frame_ms"]), 0)
            self.assertGreaterEqual(float(r["mean_image_difference"]), 0)
            self.assertLess(float(r["mean_image_difference"]), 0.5)
        # Finer meshes are closer to the SDF and to its sphere-traced image.
        self.assertGreater(int(rows[1]["triangles"]), int(rows[0]["triangles"]))
        self.assertLess(float(rows[1]["max_error"]), float(rows[0]["max_error"]))
        png = read(vtkPNGReader, os.path.join(out, "compare.png"))
        self.assertEqual(png.GetDimensions()[:2], (3 * 96, 72))
        self.assertIn("plot.png", res.stdout)
        plot = read(vtkPNGReader, os.path.join(out, "plot.png"))
        self.assertGreater(plot.GetDimensions()[0], 400)
        self.assertEqual(leftovers(out), [])

    def test_plot_skipped_without_matplotlib(self):
        out = os.path.join(OUT, "compare-noplot")
        fake = os.path.join(OUT, "fake-site")
        os.makedirs(os.path.join(fake, "matplotlib"), exist_ok=True)
        with open(os.path.join(fake, "matplotlib", "__init__.py"), "w") as f:
            f.write("raise ImportError('no matplotlib in this test')\n")
        env = dict(os.environ, PYTHONPATH=fake)
        res = run("compare", "--resolutions", "12", "--size", "64", "48", "--frames", "1",
                  "--out-dir", out, env=env)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertIn("plot skipped", res.stdout)
        self.assertTrue(os.path.exists(os.path.join(out, "compare.csv")))
        self.assertFalse(os.path.exists(os.path.join(out, "plot.png")))

    def test_bad_inputs(self):
        res = run("compare", "--resolutions", "16,x", "--out-dir", os.path.join(OUT, "c"))
        self.assertEqual(res.returncode, 2)
        self.assertIn("--resolutions", res.stderr)
        res = run("compare", "--resolutions", "4", "--out-dir", os.path.join(OUT, "c"))
        self.assertEqual(res.returncode, 2)
        res = run("compare", "--resolutions", "16")
        self.assertEqual(res.returncode, 2)
        self.assertIn("--out-dir", res.stderr)
        res = run("compare", "--resolutions", "16", "--out-dir", "/proc/no/such/dir")
        self.assertEqual(res.returncode, 1)
        self.assertIn("cannot", res.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v", *sys.argv[4:]])
