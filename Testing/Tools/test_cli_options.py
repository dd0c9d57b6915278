"""Tests of sdftrace's option parsing, shared by every command: `--help` / `-h` on each
command prints its usage and options and exits 0, and each kind of bad option exits 2
with a message naming the option. Nothing here renders or writes a file.

usage: test_cli_options.py SDFTRACE OUT_DIR COMMAND...   (the commands this build has)
"""
import os
import shutil
import subprocess
import sys
import unittest

SDFTRACE, OUT = sys.argv[1:3]
COMMANDS = sys.argv[3:]

# Every option of each command: --help must list them all.
OPTIONS = {
    "render": ["--size", "--camera", "--parallel", "--time", "--coloring", "--shadows", "--ao",
               "--steps", "--out", "--depth"],
    "sample": ["--bounds", "--dims", "--spacing", "--narrow-band", "--gradient", "--time",
               "--memory-limit", "--out"],
    "mesh": ["--bounds", "--dims", "--spacing", "--iso", "--sparse", "--no-normals", "--time",
             "--memory-limit", "--out"],
    "compare": ["--resolutions", "--size", "--frames", "--dense", "--time", "--out-dir"],
    "vdb": ["--voxel-size", "--half-width", "--name", "--compression", "--time", "--out"],
    "vdb-import": ["--grid", "--out"],
    "simulate": ["--count", "--steps", "--out-dir", "--dt", "--substeps", "--radius",
                 "--restitution", "--friction", "--damping", "--seed", "--emitter", "--gpu",
                 "--ground", "--frames", "--size"],
}

# What each command needs besides the option under test, so that only that option fails.
BASE = {
    "render": [],
    "sample": ["--out", "x.vti"],
    "mesh": ["--out", "x.vtp"],
    "compare": ["--out-dir", "x"],
    "vdb": ["--voxel-size", "0.1", "--out", "x.vdb"],
    "vdb-import": ["x.vdb", "--out", "x.vti"],
    "simulate": ["--out-dir", "x"],
}

# An option taking a value, given last without it.
VALUED = {"render": "--out", "sample": "--out", "mesh": "--out", "compare": "--out-dir",
          "vdb": "--out", "vdb-import": "--out", "simulate": "--out-dir"}


def run(*args):
    # In an empty directory: a refused command must not write anything.
    return subprocess.run([SDFTRACE, *args], capture_output=True, text=True, timeout=60,
                          cwd=OUT)


def setUpModule():
    shutil.rmtree(OUT, ignore_errors=True)
    os.makedirs(OUT)


class HelpTest(unittest.TestCase):
    def test_all_commands_built(self):
        # The seven commands, less those of the parts this build leaves out
        # (SDFTRACE_ENABLE_*=OFF: SDFTRACE_DISABLED_PARTS, set by Testing/CMakeLists.txt).
        disabled = set(filter(None, os.environ.get("SDFTRACE_DISABLED_PARTS", "").split(",")))
        parts = {"Filters": {"sample", "mesh", "compare", "vdb", "vdb-import"},
                 "OpenVDB": {"vdb", "vdb-import"}, "Particles": {"simulate"}}
        expected = set(OPTIONS).difference(*(parts.get(part, ()) for part in disabled))
        self.assertEqual(set(COMMANDS), expected)

    def test_no_command_lists_the_commands(self):
        res = run()
        self.assertEqual(res.returncode, 2)
        for command in COMMANDS:
            self.assertIn("  " + command + " ", res.stderr)
        res = run("--help")
        self.assertEqual(res.returncode, 0, res.stderr)
        for command in COMMANDS:
            self.assertIn("  " + command + " ", res.stdout)

    def test_help_of_each_command(self):
        for command in COMMANDS:
            for flag in ("--help", "-h"):
                with self.subTest(command=command, flag=flag):
                    res = run(command, flag)
                    self.assertEqual(res.returncode, 0, res.stderr)
                    self.assertTrue(res.stdout.startswith("usage: sdftrace " + command + " "),
                                    res.stdout)
                    listed = [line.split()[0] for line in res.stdout.splitlines()
                              if line.startswith("  -")]
                    for option in OPTIONS[command]:
                        self.assertIn(option, listed)
                        self.assertIn(option, res.stdout.split("\n\n")[0])  # in the usage
                    self.assertIn("-h,", listed)
                    self.assertEqual(res.stderr, "")

    def test_help_wins_over_other_arguments(self):
        for command in COMMANDS:
            with self.subTest(command=command):
                res = run(command, "--frobnicate", "--help")
                self.assertEqual(res.returncode, 0, res.stderr)
                self.assertIn("usage: sdftrace " + command, res.stdout)

    def test_help_describes_values(self):
        def words(text):  # the help is wrapped: compare without the line breaks
            return " ".join(text.split())

        res = run("render", "--help")
        self.assertIn("--camera PX PY PZ FX FY FZ [UX UY UZ]", words(res.stdout))
        self.assertIn("--coloring solid|nodes|steps", words(res.stdout))
        self.assertIn("two integers in [1, 16384]", words(res.stdout))
        if "sample" in COMMANDS:
            usage = words(run("sample", "--help").stdout.split("\n\n")[0])
            self.assertIn("[--dims NX NY NZ | --spacing H]", usage)
            self.assertIn(" --out f.vti", usage)  # required: no brackets
            self.assertNotIn("[--out", usage)


class BadOptionTest(unittest.TestCase):
    def refused(self, command, args, *words):
        res = run(command, *BASE[command], *args)
        self.assertEqual(res.returncode, 2, (command, args, res.stdout, res.stderr))
        self.assertTrue(res.stderr.startswith("sdftrace: "), res.stderr)
        for word in words:
            self.assertIn(word, res.stderr, (command, args))
        self.assertIn("sdftrace " + command + " --help", res.stderr)
        self.assertEqual(os.listdir(OUT), [])
        return res.stderr

    def test_unknown_option(self):
        for command in COMMANDS:
            with self.subTest(command=command):
                self.refused(command, ["--frobnicate"], "unknown option '--frobnicate'")

    def test_missing_value(self):
        for command in COMMANDS:
            with self.subTest(command=command):
                res = run(command, *BASE[command], VALUED[command])
                self.assertEqual(res.returncode, 2, res.stderr)
                self.assertIn(VALUED[command] + " needs ", res.stderr)
        # A value that is another option is missing too.
        self.refused("render", ["--out", "--parallel"], "--out needs ")
        self.refused("render", ["--size", "64", "--parallel"], "--size needs ", "1 given")

    def test_size_must_be_integers(self):
        for command in ("render", "compare", "simulate"):
            if command in COMMANDS:
                with self.subTest(command=command):
                    self.refused(command, ["--size", "1.5", "2.7"], "--size", "'1.5'",
                                 "not an integer")

    def test_negative_steps(self):
        for command in ("render", "simulate"):
            if command in COMMANDS:
                with self.subTest(command=command):
                    self.refused(command, ["--steps", "-3"], "--steps", "'-3'", "out of range")

    def test_non_numbers(self):
        cases = [("render", ["--time", "soon"], "--time", "not a number"),
                 ("render", ["--time", "inf"], "--time", "not finite"),
                 ("render", ["--camera", "0", "0", "x", "0", "0", "0"], "--camera", "'x'"),
                 ("render", ["--camera", "0", "0", "5", "0", "0", "0", "0", "1"], "--camera",
                  "six or nine numbers", "8 given"),
                 ("render", ["--coloring", "rainbow"], "--coloring", "'rainbow'"),
                 ("render", ["--shadows", "yes"], "--shadows", "'yes'"),
                 ("render", ["--camera", "1", "1", "1", "1", "1", "1"], "--camera",
                  "position must differ from the focal point"),
                 ("render", ["--camera", "0", "0", "5", "0", "0", "0", "0", "0", "1"],
                  "--camera", "parallel to the view direction"),
                 ("render", ["--steps", "12.5"], "--steps", "not an integer"),
                 ("render", ["one.json", "two.json"], "unexpected argument 'two.json'"),
                 # The depth image holds float arrays and field data: .vti only.
                 ("render", ["--depth", "x.png"], "--depth", "'x.png'", ".vti"),
                 ("render", ["--depth", "depth"], "--depth", "'depth'", ".vti"),
                 ("render", ["--depth", ""], "--depth", "empty"),
                 ("simulate", ["--count", "0"], "--count", "out of range"),
                 ("simulate", ["--dt", "-1"], "--dt", "positive"),
                 ("simulate", ["--restitution", "2"], "--restitution", "[0, 1]"),
                 ("simulate", ["--radius", "0.2", "0.1"], "--radius"),
                 ("simulate", ["--emitter", "1", "0", "0", "1", "0", "1"], "--emitter"),
                 # --frames N counts steps between frames; it is no longer an on/off switch.
                 ("simulate", ["--frames", "-1"], "--frames", "out of range"),
                 ("simulate", ["--frames", "on"], "--frames", "'on'"),
                 ("simulate", ["--frame-every", "2"], "unknown option '--frame-every'")]
        if "sample" in COMMANDS:
            cases += [("sample", ["--dims", "4", "4.5", "4"], "--dims", "not an integer"),
                      ("sample", ["--spacing", "0.5", "--dims", "4", "4", "4"], "not both"),
                      ("mesh", ["--iso", "x"], "--iso", "not a number"),
                      ("compare", ["--resolutions", "16,x"], "--resolutions"),
                      ("compare", ["--frames", "0"], "--frames", "out of range")]
        if "vdb" in COMMANDS:
            cases += [("vdb", ["--compression", "lzma"], "--compression", "none, zip or blosc"),
                      ("vdb", ["--name", ""], "--name", "empty")]
        for command, args, *words in cases:
            if command not in COMMANDS:
                continue
            with self.subTest(command=command, args=args):
                self.refused(command, args, *words)

    def test_required(self):
        if "vdb" in COMMANDS:
            self.assertIn("vdb needs --voxel-size",
                          run("vdb", "--out", "x.vdb").stderr)
            self.assertIn("vdb-import needs f.vdb", run("vdb-import", "--out", "x.vti").stderr)
        if "sample" in COMMANDS:
            res = run("sample")
            self.assertEqual(res.returncode, 2)
            self.assertIn("sample needs --out", res.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
