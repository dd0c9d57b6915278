"""Runs Examples/Python/compare_with_marching_cubes.py at three resolutions and checks its
table: finer meshes have more triangles, a smaller distance error and a rendering closer
to the sphere-traced one."""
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
print("compare example:", triangles, rms, difference)
