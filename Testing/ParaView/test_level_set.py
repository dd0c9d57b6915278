"""pvbatch: an image of distances becomes a sphere-traced level set. An SDF Sphere is
sampled (SDF Sample), turned into SDF data by SDF Level Set (a grid node) and shown as
SDF Surface; its frame must match the analytic sphere's SDF Surface frame of the same
camera and must show the sphere (not an empty view)."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview import simple  # noqa: E402
from paraview.simple import CreateView, Hide, servermanager  # noqa: E402

import numpy  # noqa: E402

args = T.parse_args()
T.load_plugin(args.plugin)
T.check(hasattr(simple, "SDFLevelSet"), "the plugin has no SDF Level Set filter")

sphere = simple.SDFSphere(Center=[0.0, 0.0, 0.0], Radius=1.0)
sample = simple.SDFSample(Input=sphere, SampleDimensions=[40, 40, 40])
level = simple.SDFLevelSet(Input=sample)
level.UpdatePipeline(0.0)
data = servermanager.Fetch(level)
fd = data.GetFieldData()
T.check(fd.GetAbstractArray("SDF") is not None, "the level set carries no SDF")
text = fd.GetAbstractArray("SDF").GetValue(0)
T.check('"grid"' in text, "the level set's SDF is not a grid node: " + text)
T.check(fd.GetArray("SDFGrid0") is not None, "no grid values in the field data")
T.check(fd.GetArray("SDFGrid0").GetNumberOfTuples() == 40 ** 3, "grid values of the wrong size")

view = CreateView("RenderView")
T.setup_view(view)
analytic_png = os.path.join(args.out, "level-set-analytic.png")
grid_png = os.path.join(args.out, "level-set-grid.png")
T.show_sdf(sphere, view)
T.render_to(view, analytic_png)
Hide(sphere, view)
T.show_sdf(level, view)
T.render_to(view, grid_png)

analytic = T.read_png(analytic_png)
grid = T.read_png(grid_png)
background = numpy.array([int(round(255 * c)) for c in T.BACKGROUND])
sphere_pixels = (numpy.abs(grid - background).max(axis=2) > 30).mean()
analytic_pixels = (numpy.abs(analytic - background).max(axis=2) > 30).mean()
print("sphere pixels: level set %.4f, analytic %.4f" % (sphere_pixels, analytic_pixels))
T.check(analytic_pixels > 0.05, "the analytic sphere is not visible")
T.check(sphere_pixels > 0.05, "the level set renders an empty view")
T.check(abs(sphere_pixels - analytic_pixels) < 0.01, "the level set's silhouette differs")
# Trilinear over a 40^3 grid of a 3.x box: the surface moves by far less than a pixel
# in most places; shading differs slightly from the analytic normals.
T.compare("level set vs analytic sphere", grid_png, analytic_png, 2.0, 0.02)

# A .vdb import carries its own SDF: the reader's image shows as SDF Surface directly.
if hasattr(simple, "SDFOpenVDBLevelSetReader"):
    from paraview.simple import SaveData  # noqa: E402
    vdb = os.path.join(args.out, "level-set-sphere.vdb")
    if os.path.exists(vdb):
        os.remove(vdb)
    SaveData(vdb, proxy=sphere, VoxelSize=0.05)
    reader = simple.SDFOpenVDBLevelSetReader(FileName=vdb)
    reader.UpdatePipeline()
    T.check(reader.GetDataInformation().GetDataSetTypeAsString() == "vtkImageData",
            "the .vdb reader does not give an image")
    Hide(level, view)
    T.show_sdf(reader, view)
    vdb_png = os.path.join(args.out, "level-set-vdb.png")
    T.render_to(view, vdb_png)
    imported = T.read_png(vdb_png)
    vdb_pixels = (numpy.abs(imported - background).max(axis=2) > 30).mean()
    print("sphere pixels: .vdb import %.4f" % vdb_pixels)
    T.check(abs(vdb_pixels - analytic_pixels) < 0.01, "the .vdb import's silhouette differs")
    T.compare(".vdb import vs analytic sphere", vdb_png, analytic_png, 2.0, 0.02)
else:
    print("no OpenVDB in this build: the .vdb import is not traced")
print("OK")
