"""The README's pvbatch example, as written: README.md shows Examples/ParaView/render_scene.py
verbatim, and the script renders the default scene's SDF as "SDF Surface" beside a mesh
ball: the frame holds the column's blue, the blend's green and the ball's grey.

Run by CTest with pvpython: test_example.py --pvbatch PVBATCH --plugin SDFTrace.so --out DIR
"""
import argparse
import os
import subprocess
import sys

import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--pvbatch", required=True)
p.add_argument("--plugin", required=True)
p.add_argument("--out", required=True)
args, _ = p.parse_known_args()

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
script = os.path.join(root, "Examples", "ParaView", "render_scene.py")
with open(script) as f:
    text = f.read()
with open(os.path.join(root, "README.md")) as f:
    readme = f.read()
T.check("```python\n" + text + "```" in readme,
        "README.md does not show Examples/ParaView/render_scene.py as it is")

png = os.path.join(args.out, "example.png")
if os.path.exists(png):
    os.remove(png)
res = subprocess.run([args.pvbatch, "--force-offscreen-rendering", script, args.plugin, png],
                     capture_output=True, text=True, timeout=240)
T.check(res.returncode == 0, "the example failed: " + res.stdout[-2000:] + res.stderr[-2000:])
img = T.read_png(png)
T.check(img.shape[:2] == (600, 800), "the example wrote a %s image" % (img.shape,))
r, g, b = img[:, :, 0], img[:, :, 1], img[:, :, 2]
blue = ((b > r + 40) & (b > g + 20)).mean()
green = ((g > r + 8) & (g > b + 30)).mean()  # the blend: olive green
grey = ((numpy.abs(r - g) < 12) & (numpy.abs(g - b) < 12) & (r > 150)).mean()
print("blue %.3f, green %.3f, grey %.3f of the frame" % (blue, green, grey))
T.check(blue > 0.03 and green > 0.01 and grey > 0.002,
        "the example's frame lacks the column, the blend or the ball")
print("OK")
