"""Faults and bad inputs of the `sdftrace` binary: a full disk (a file-size limit), SIGTERM and
SIGINT in the middle of a write, allocations too large for memory, truncated and nonsense inputs,
and the messages they give. Each case must exit non-zero (never by a signal it did not receive),
name the problem, leave no temporary file and keep an existing output intact.

usage: test_bad_inputs.py SDFTRACE OUT_DIR COMMAND... [-- unittest arguments]
(the COMMANDs are those this build has; the tests of the others are skipped)
"""
import glob
import json
import os
import shutil
import signal
import subprocess
import sys
import time
import unittest

SDFTRACE, OUT = sys.argv[1:3]
_rest = sys.argv[3:]
COMMANDS = set(_rest[:_rest.index("--")] if "--" in _rest else _rest)
UNITTEST_ARGS = _rest[_rest.index("--") + 1:] if "--" in _rest else []

OLD = b"the previous output, which a failed run must keep\n"


def run(*args, limits="", timeout=240):
    """sdftrace with args, under the shell limits given (e.g. "ulimit -f 16")."""
    if limits:
        cmd = ["bash", "-c", limits + '; exec "$0" "$@"', SDFTRACE, *args]
    else:
        cmd = [SDFTRACE, *args]
    return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)


def leftovers(directory):
    return glob.glob(os.path.join(directory, "*.tmp*"))


def out_dir(name):
    d = os.path.join(OUT, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    return d


def old_file(path):
    with open(path, "wb") as f:
        f.write(OLD)
    return path


def content(path):
    with open(path, "rb") as f:
        return f.read()


def needs(*commands):
    missing = [c for c in commands if c not in COMMANDS]
    return unittest.skipIf(missing, "this build has no " + " ".join(missing))


def setUpModule():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)


class Case(unittest.TestCase):
    def assertFailed(self, res, *messages, status=1):
        """Exit status `status` (not a signal), each message in stderr, stderr short."""
        self.assertEqual(res.returncode, status, res.stderr)
        for m in messages:
            self.assertIn(m, res.stderr)
        self.assertLess(len(res.stderr), 4000, "a short message, not the input echoed")


@needs("sample", "mesh")
class FullDiskTest(Case):
    """A write beyond the file-size limit (ulimit -f, in KiB) fails as on a full disk:
    SIGXFSZ is ignored, the write reports EFBIG, the command says so and exits 1."""

    def check(self, d, target, res):
        self.assertFailed(res, "cannot write")
        self.assertTrue("File too large" in res.stderr or "file-size limit" in res.stderr,
                        res.stderr)
        self.assertEqual(content(target), OLD)
        self.assertEqual(leftovers(d), [])

    def test_mesh_formats(self):
        d = out_dir("disk-mesh")
        for ext in ("vtp", "ply", "stl"):
            with self.subTest(ext=ext):
                target = old_file(os.path.join(d, "m." + ext))
                res = run("mesh", "--dims", "96", "96", "96", "--out", target,
                          limits="ulimit -f 16")
                self.check(d, target, res)
        # The limit is what fails: the same command without it succeeds.
        res = run("mesh", "--dims", "96", "96", "96", "--out", os.path.join(d, "m.ply"))
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertGreater(os.path.getsize(os.path.join(d, "m.ply")), 16 * 1024)

    def test_sample(self):
        d = out_dir("disk-sample")
        target = old_file(os.path.join(d, "s.vti"))
        self.check(d, target, run("sample", "--dims", "64", "64", "64", "--out", target,
                                  limits="ulimit -f 64"))

    @needs("vdb", "vdb-import")
    def test_vdb_and_vdb_import(self):
        d = out_dir("disk-vdb")
        good = os.path.join(d, "good.vdb")
        res = run("vdb", "--voxel-size", "0.05", "--out", good)
        self.assertEqual(res.returncode, 0, res.stderr)
        target = old_file(os.path.join(d, "v.vdb"))
        self.check(d, target, run("vdb", "--voxel-size", "0.05", "--out", target,
                                  limits="ulimit -f 64"))
        target = old_file(os.path.join(d, "v.vti"))
        self.check(d, target, run("vdb-import", good, "--out", target, limits="ulimit -f 64"))

    @needs("simulate")
    def test_simulate_series(self):
        d = out_dir("disk-simulate")
        pvd = old_file(os.path.join(d, "particles.pvd"))
        res = run("simulate", "--gpu", "off", "--count", "3000", "--steps", "3", "--out-dir", d,
                  limits="ulimit -f 64")
        self.check(d, pvd, res)


@needs("sample")
class SignalTest(Case):
    """SIGTERM or SIGINT in the middle of a write removes the temporary file and ends the
    process by that signal."""

    def interrupt(self, sig):
        d = out_dir("signal-%d" % sig)
        target = os.path.join(d, "big.vti")
        # The signal's default action, whatever the test runner inherited (a background
        # shell starts its jobs with SIGINT ignored, and ignored signals stay ignored).
        proc = subprocess.Popen([SDFTRACE, "sample", "--dims", "420", "420", "420", "--out",
                                 target], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                preexec_fn=lambda: signal.signal(sig, signal.SIG_DFL))
        # Wait for the write: a temporary file that has data (the early check of the
        # output leaves an empty one for a moment).
        deadline = time.time() + 120
        started = False
        while time.time() < deadline and proc.poll() is None and not started:
            started = any(os.path.getsize(f) > 1 << 20 for f in leftovers(d)
                          if os.path.exists(f))
            time.sleep(0.005)
        self.assertTrue(started, "the write was never seen in progress")
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=60)
        self.assertEqual(proc.returncode, -sig, err)
        self.assertEqual(leftovers(d), [])
        self.assertFalse(os.path.exists(target))

    def test_sigterm(self):
        self.interrupt(signal.SIGTERM)

    def test_sigint(self):
        self.interrupt(signal.SIGINT)


class AllocationTest(Case):
    """Sizes are checked before allocating: a refusal naming the size and the option."""

    @needs("mesh")
    def test_sparse_mesh_too_large(self):
        d = out_dir("alloc-mesh")
        target = old_file(os.path.join(d, "m.vtp"))
        res = run("mesh", "--sparse", "--dims", "100000", "100000", "100000", "--out", target)
        self.assertFailed(res, "--dims", "MiB", "bricks")
        self.assertEqual(content(target), OLD)
        self.assertEqual(leftovers(d), [])

    @needs("simulate")
    def test_simulate_count_under_address_space_limit(self):
        d = out_dir("alloc-simulate")
        res = run("simulate", "--gpu", "off", "--count", "5e8", "--steps", "1", "--out-dir", d,
                  limits="ulimit -v 4000000")
        self.assertFailed(res, "--count", "GiB", "ulimit -v")
        self.assertEqual(os.listdir(d), [])

    @needs("vdb", "vdb-import")
    def test_vdb_import_of_a_huge_box(self):
        d = out_dir("alloc-vdb")
        # Two small spheres 205 units apart at voxel size 0.1: a file of kilobytes whose
        # active box is 2065^3 voxels, a 35 GB image.
        scene = os.path.join(d, "two.json")
        with open(scene, "w") as f:
            json.dump({"sdf": {"type": "union", "children": [
                {"type": "sphere", "center": [0, 0, 0], "radius": 0.5},
                {"type": "sphere", "center": [205, 205, 205], "radius": 0.5}]}}, f)
        vdb = os.path.join(d, "two.vdb")
        res = run("vdb", scene, "--voxel-size", "0.1", "--out", vdb)
        self.assertEqual(res.returncode, 0, res.stderr)
        self.assertLess(os.path.getsize(vdb), 1 << 20)
        target = old_file(os.path.join(d, "two.vti"))
        res = run("vdb-import", vdb, "--out", target, limits="ulimit -v 16000000")
        self.assertFailed(res, "MiB", "--memory-limit")
        self.assertRegex(res.stderr, r"20\d\d x 20\d\d x 20\d\d voxels")
        res = run("vdb-import", vdb, "--memory-limit", "100", "--out", target)
        self.assertFailed(res, "more than the memory limit of 100 MiB", "--memory-limit")
        self.assertEqual(content(target), OLD)
        self.assertEqual(leftovers(d), [])


@needs("vdb", "vdb-import")
class TruncatedInputTest(Case):
    def test_truncated_vdb_fails_fast(self):
        d = out_dir("truncated")
        good = os.path.join(d, "good.vdb")
        res = run("vdb", "--voxel-size", "0.05", "--out", good)
        self.assertEqual(res.returncode, 0, res.stderr)
        data = content(good)
        for size in (8, 100, 1000, len(data) // 2, len(data) - 1):
            with self.subTest(size=size):
                cut = os.path.join(d, "cut.vdb")
                with open(cut, "wb") as f:
                    f.write(data[:size])
                start = time.time()
                res = run("vdb-import", cut, "--out", os.path.join(d, "cut.vti"), timeout=60)
                self.assertLess(time.time() - start, 10)
                self.assertFailed(res, "cut.vdb")
                self.assertFalse(os.path.exists(os.path.join(d, "cut.vti")))


class NonsenseTest(Case):
    @needs("vdb", "vdb-import")
    def test_vdb_huge_voxel_size(self):
        d = out_dir("nonsense-vdb")
        target = os.path.join(d, "huge.vdb")
        res = run("vdb", "--voxel-size", "1e300", "--out", target)
        self.assertFailed(res, "voxel size", "float range")
        self.assertFalse(os.path.exists(target))

    @needs("vdb", "vdb-import")
    def test_wrong_extensions(self):
        d = out_dir("nonsense-ext")
        res = run("vdb-import", os.path.join(d, "any.vdb"), "--out", os.path.join(d, "x.png"))
        self.assertFailed(res, "--out", ".vti", ".png", status=2)
        res = run("vdb", "--voxel-size", "0.1", "--out", os.path.join(d, "x.png"))
        self.assertFailed(res, "--out", ".vdb", status=2)
        self.assertEqual(os.listdir(d), [])

    @needs("simulate")
    def test_simulate_dt_beyond_the_float_range(self):
        d = out_dir("nonsense-dt")
        for dt in ("1e300", "1e-60"):
            with self.subTest(dt=dt):
                res = run("simulate", "--gpu", "off", "--count", "100", "--steps", "3", "--dt",
                          dt, "--out-dir", d)
                self.assertFailed(res, "--dt", "float range")
        self.assertEqual(os.listdir(d), [])


class MessageTest(Case):
    @needs("sample", "mesh")
    def test_huge_bounds(self):
        d = out_dir("message-bounds")
        for cmd, ext in (("sample", "vti"), ("mesh", "vtp")):
            with self.subTest(cmd=cmd):
                res = run(cmd, "--bounds", "-1e308", "1e308", "-1", "1", "-1", "1", "--dims", "8",
                          "8", "8", "--out", os.path.join(d, "b." + ext))
                self.assertFailed(res, "--bounds", "too large")
                self.assertNotIn("too many points", res.stderr)

    def test_missing_directory(self):
        d = out_dir("message-dir")
        missing = os.path.join(d, "no", "such")
        cases = [("sample", "--dims", "8", "8", "8", "--out", missing + "/x.vti"),
                 ("mesh", "--dims", "16", "16", "16", "--out", missing + "/x.vtp"),
                 ("mesh", "--dims", "16", "16", "16", "--out", missing + "/x.ply"),
                 ("vdb", "--voxel-size", "0.2", "--out", missing + "/x.vdb"),
                 ("vdb-import", os.path.join(d, "in.vdb"), "--out", missing + "/x.vti")]
        for args in cases:
            if args[0] not in COMMANDS:
                continue
            with self.subTest(args=args[0] + " " + args[-1]):
                res = run(*args)
                self.assertFailed(res, "does not exist", os.path.join(d, "no", "such"))
                self.assertNotIn("disk space", res.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]] + UNITTEST_ARGS, verbosity=2)
