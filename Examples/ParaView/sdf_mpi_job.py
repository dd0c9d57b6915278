"""A big sampling or OpenVDB export job for pvbatch, on one rank or many:

    mpiexec -np 64 pvbatch sdf_mpi_job.py --plugin /path/to/SDFTrace.so \\
        --scene scene.json --dims 1024 1024 1024 --vti out/scene.pvti
    mpiexec -np 64 pvbatch sdf_mpi_job.py --plugin /path/to/SDFTrace.so \\
        --scene scene.json --voxel-size 0.002 --vdb out/scene.vdb

Sampling: each rank samples its slab of the grid (SDF Sample honours the piece's
extent) and, with --vti, writes it as one piece of a .pvti. Export: each rank builds the
OpenVDB leaves of its slab, rank 0 gathers them and writes the one .vdb. --repeat N
prints the best of N timings of the computation (the sampling alone, or the whole export)
and rank 0's CPU time (all its threads) for it.
"""
import argparse
import os
import time

from paraview import simple
from paraview.modules.vtkRemotingCore import vtkProcessModule

p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True, help="SDFTrace.so")
p.add_argument("--scene", help="scene JSON (default: the embedded default scene)")
p.add_argument("--time", type=float, default=0.0)
p.add_argument("--dims", type=int, nargs=3, help="sample the SDF on this grid")
p.add_argument("--narrow-band", action="store_true")
p.add_argument("--vti", help="write the sampled grid (.pvti: one piece per rank)")
p.add_argument("--voxel-size", type=float, help="export an OpenVDB level set")
p.add_argument("--half-width", type=float, default=3.0)
p.add_argument("--vdb", help="the .vdb file (with --voxel-size)")
p.add_argument("--repeat", type=int, default=1)
p.add_argument("--check", action="store_true",
               help="read the outputs back and check them (a test of this script)")
args, _ = p.parse_known_args()

simple.LoadPlugin(args.plugin, remote=False)
ranks = vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
scene = simple.SDFScene(FileName=args.scene) if args.scene else simple.SDFScene()
scene.UpdatePipeline(args.time)

if args.dims:
    sample = simple.SDFSample(Input=scene, SampleDimensions=args.dims,
                              NarrowBand=1 if args.narrow_band else 0)
    best = cpu = float("inf")
    for _ in range(args.repeat):
        # A property changed and set back: the next update samples again.
        sample.SampleDimensions = [args.dims[0], args.dims[1], args.dims[2] + 1]
        sample.SampleDimensions = args.dims
        t0, c0 = time.perf_counter(), time.process_time()
        sample.UpdatePipeline(args.time)
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    print("sample %dx%dx%d on %d ranks: %.3f s (rank 0 CPU %.3f s)"
          % (*args.dims, ranks, best, cpu))
    if args.vti:
        simple.SaveData(args.vti, proxy=sample)
        print("wrote " + args.vti)

if args.voxel_size:
    if not args.vdb:
        raise SystemExit("--voxel-size needs --vdb")
    best = cpu = float("inf")
    for _ in range(args.repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        simple.SaveData(args.vdb, proxy=scene, VoxelSize=args.voxel_size,
                        HalfWidth=args.half_width)
        best = min(best, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    print("export voxel size %g on %d ranks: %.3f s (rank 0 CPU %.3f s, %s)"
          % (args.voxel_size, ranks, best, cpu, args.vdb))

if args.check:
    # The files are whole: the .pvti holds every rank's piece, the .vdb a level set.
    if args.vti:
        image = simple.XMLPartitionedImageDataReader(FileName=[args.vti])
        image.UpdatePipeline()
        extent = list(image.GetDataInformation().GetExtent())
        if extent != [0, args.dims[0] - 1, 0, args.dims[1] - 1, 0, args.dims[2] - 1]:
            raise SystemExit("the .pvti covers the extent %s" % extent)
        folder = os.path.splitext(args.vti)[0]
        pieces = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
        if len(pieces) != ranks:
            raise SystemExit("the .pvti has the piece files %s for %d ranks" % (pieces, ranks))
        print("pvti: extent %s, piece files %s" % (extent, pieces))
    if args.vdb:
        vdb = simple.SDFOpenVDBLevelSetReader(FileName=args.vdb)
        vdb.UpdatePipeline()
        lo, hi = vdb.PointData["Distance"].GetRange()
        if not lo < 0 < hi:
            raise SystemExit("the .vdb has no sign change")
    print("checked: %d ranks" % ranks)
