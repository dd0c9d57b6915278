"""Runs Examples/Python/compare_with_marching_cubes.py at three resolutions and checks its
table: finer meshes have more triangles, a smaller distance error and a rendering closer
to the sphere-traced one; a faulty scene file is reported once."""
import csv
import os
import subprocess
import sys
import tempfile

example = sys.argv[1]
with tempfile.TemporaryDirectory() as tmp:
    out = os.path.join(tmp, "compare.csv")
    subprocess.run([sys.executable, example, "--resolutions", "16,32,64", "--out", out],
                   check=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))

assert [int(r["resolution"]) for r in rows] == [16, 32, 64], rows
triangles = [int(r["triangles"]) for r in rows]
rms = [float(r["rms_error"]) for r in rows]
worst = [float(r["max_error"]) for r in rows]
difference = [float(r["mean_image_difference"]) for r in rows]
assert triangles[0] < triangles[1] < triangles[2], triangles
# The error of marching cubes falls with the voxel size: at least 1.5x per doubling.
assert rms[1] * 1.5 < rms[0] and rms[2] * 1.5 < rms[1], rms
assert worst[2] < worst[0], worst
# The mesh's rendering approaches the sphere-traced one, and the finest is close to it.
assert difference[2] < difference[0], difference
assert difference[2] < 0.02, difference

# A faulty scene file: a non-zero exit whose message names the file once (VTK's own
# error line would name it a second time).
with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "bad.json")
    with open(bad, "w") as f:
        f.write('{"sdf": {"type": "sphere", "radius": -1}}')
    res = subprocess.run([sys.executable, example, bad, "--resolutions", "8",
                          "--out", os.path.join(tmp, "never.csv")],
                         capture_output=True, text=True)
assert res.returncode != 0, res
assert "/sdf/radius: must be a positive number, got -1" in res.stderr, res.stderr
assert res.stderr.count(bad) == 1, res.stderr
print("compare example:", triangles, rms, difference)
