"""mpiexec pvbatch, two ranks of which rank 1 cannot read the scene (a relative file name
that resolves on rank 0 only, as on a cluster whose nodes do not share the folder): the
SDF OpenVDB writer ends on every rank with an error naming rank 1 and writes nothing,
instead of rank 0 waiting forever for rank 1's leaves.

Run by CTest as sdftrace.paraview.mpi.writer_error (Testing/ParaView/CMakeLists.txt): an
MPMD mpiexec starts rank 0 in a folder holding scene.json and rank 1 in one without it.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import sdf_pv_mpi as M  # noqa: E402

from paraview import simple  # noqa: E402
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True)
p.add_argument("--vdb", required=True, help="the file that must not be written")
args, _ = p.parse_known_args()
T.load_plugin(args.plugin)
T.check(M.number_of_ranks() == 2, "run on %d ranks, expected 2" % M.number_of_ranks())
T.check(os.path.exists("scene.json"), "rank 0 runs in a folder without scene.json")
if os.path.exists(args.vdb):
    os.remove(args.vdb)

scene = simple.SDFScene(FileName="scene.json")
writer = simple.CreateWriter(args.vdb, scene)
writer.VoxelSize = 0.05
# Rank 0's messages, caught (rank 1's go to its stderr).
errors = vtkStringOutputWindow()
previous = vtkOutputWindow.GetInstance()
vtkOutputWindow.SetInstance(errors)
writer.UpdatePipeline(0.0)
vtkOutputWindow.SetInstance(previous)
text = errors.GetOutput()
print("rank 0's errors:\n" + text)
T.check("Nothing written: process 1 of 2 could not start the write" in text,
        "rank 0 does not say that rank 1 stopped the write")
T.check(not os.path.exists(args.vdb), "%s was written" % args.vdb)
print("OK")
