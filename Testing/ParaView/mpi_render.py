"""mpiexec -np N pvbatch: the test scene's SDF Surface beside a mesh sphere, composited by
IceT from the ranks' slabs, equals the one-rank baseline of the same frame
(ParaViewSDFMesh, which test_render.py writes) on any number of ranks, and the mesh
shows where it is in front of the SDF.

The render of the MPI stress (mpi_stress.py); runs with the arguments of
sdf_pv_test.parse_args() plus --ranks N (the ranks mpiexec started).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import sdf_pv_mpi as M  # noqa: E402

from paraview import simple  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--ranks", type=int, required=True, help="the ranks mpiexec started")
extra, _ = p.parse_known_args()
args = T.parse_args()
T.load_plugin(args.plugin)

ranks = M.number_of_ranks()
print("ranks: %d" % ranks)
T.check(ranks == extra.ranks, "pvbatch runs on %d ranks, expected %d" % (ranks, extra.ranks))

scene = simple.SDFScene(FileName=args.scene)
scene.UpdatePipeline(0.0)
view = simple.CreateView("RenderView")
T.setup_view(view)
T.show_sdf(scene, view)
mesh = simple.Sphere(Center=[0.0, 0.0, 1.1], Radius=0.5, ThetaResolution=48, PhiResolution=48)
md = simple.Show(mesh, view)
md.DiffuseColor = [0.9, 0.3, 0.3]
md.AmbientColor = [0.9, 0.3, 0.3]

frame = os.path.join(args.out, "mpi-render-np%d-%d.png" % (ranks, os.getpid()))
T.render_to(view, frame)
# The baseline is read, never written (SDFTRACE_UPDATE_BASELINES is test_render.py's).
baseline = os.path.join(args.baselines, "ParaViewSDFMesh.png")
T.compare("ParaViewSDFMesh vs baseline", frame, baseline, 0.5, 0.002)
img = T.read_png(frame)
red = (img[:, :, 0] > 120) & (img[:, :, 1] < 90) & (img[:, :, 2] < 90)
T.check(red.sum() > 200, "the mesh sphere is hidden (%d red pixels)" % red.sum())
# A passing frame is not kept (the stress renders hundreds); a failing one stays.
os.remove(frame)
print("OK")
