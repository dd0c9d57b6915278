"""pvbatch: the sampling, meshing, mesh-accuracy and OpenVDB proxies of the plugin in a
ParaView pipeline after the SDF Scene source: the image holds signed distances, the
mesh lies on the surface (SDF Mesh Accuracy), the .vdb written through SaveData reads
back with the plugin's reader, and the mesh renders beside the SDF Surface."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402

from paraview import simple  # noqa: E402
from paraview.simple import CreateView, SaveData, Show, servermanager  # noqa: E402

args = T.parse_args()
T.load_plugin(args.plugin)

scene = simple.SDFScene(FileName=args.scene)

# Sample: distances of both signs over the padded box, SDF arrays kept.
sample = simple.SDFSample(Input=scene, SampleDimensions=[24, 24, 24])
sample.UpdatePipeline(0.0)
info = sample.GetDataInformation()
T.check(info.GetNumberOfPoints() == 24 ** 3, "sample has %d points" % info.GetNumberOfPoints())
lo, hi = sample.PointData["Distance"].GetRange()
print("Distance range: %g %g" % (lo, hi))
T.check(lo < 0 < hi, "distances do not change sign: %g %g" % (lo, hi))
image = servermanager.Fetch(sample)
T.check(image.GetFieldData().GetAbstractArray("SDF") is not None, "the image lost the SDF")

# Mesh and its accuracy against the SDF the mesh carries.
mesh = simple.SDFMesh(Input=scene, SampleDimensions=[48, 48, 48])
mesh.UpdatePipeline(0.0)
cells = mesh.GetDataInformation().GetNumberOfCells()
T.check(cells > 1000, "mesh has %d triangles" % cells)
accuracy = simple.SDFMeshAccuracy(Input=mesh)
accuracy.UpdatePipeline(0.0)
acc = servermanager.Fetch(accuracy)
worst = acc.GetFieldData().GetArray("MaxDistanceError").GetValue(0)
print("MaxDistanceError: %g" % worst)
# Flying edges puts vertices on cell edges by linear interpolation: within a fraction of
# the cell size (here about 3 / 48) of the surface.
T.check(worst < 0.05, "mesh far from the SDF: %g" % worst)
T.check(acc.GetPointData().GetArray("DistanceError") is not None, "no DistanceError array")

# The same with the SDF as the second input.
accuracy2 = simple.SDFMeshAccuracy(Input=mesh, SDF=scene)
accuracy2.UpdatePipeline(0.0)
worst2 = servermanager.Fetch(accuracy2).GetFieldData().GetArray("MaxDistanceError").GetValue(0)
T.check(abs(worst2 - worst) < 1e-9, "SDF input gives %g, the mesh's own SDF %g" % (worst2, worst))

# OpenVDB, when the plugin has it.
if hasattr(simple, "SDFOpenVDBLevelSetReader"):
    vdb = os.path.join(args.out, "paraview-scene.vdb")
    if os.path.exists(vdb):
        os.remove(vdb)
    SaveData(vdb, proxy=scene, VoxelSize=0.04)
    T.check(os.path.exists(vdb) and os.path.getsize(vdb) > 0, "no .vdb written")
    reader = simple.SDFOpenVDBLevelSetReader(FileName=vdb)
    reader.UpdatePipeline()
    rlo, rhi = reader.PointData["Distance"].GetRange()
    print("read back: %d points, Distance %g %g"
          % (reader.GetDataInformation().GetNumberOfPoints(), rlo, rhi))
    T.check(rlo < 0 < rhi, "the level set read back has no sign change")
else:
    print("no OpenVDB in this build: the .vdb proxies are not tested")

# The mesh beside the traced surface: both visible in one frame.
view = CreateView("RenderView")
T.setup_view(view)
shifted = simple.Transform(Input=mesh)
shifted.Transform.Translate = [0.0, 0.0, -2.5]
md = Show(shifted, view)
md.DiffuseColor = [0.9, 0.6, 0.2]
T.show_sdf(scene, view)
frame = os.path.join(args.out, "paraview-sdf-and-mesh.png")
T.render_to(view, frame)
T.compare_baseline("ParaViewSDFAndMesh", frame, args.baselines)
print("OK")
