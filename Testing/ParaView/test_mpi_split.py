"""mpiexec -np N pvbatch: the SDF Sample, SDF Mesh and OpenVDB writer proxies split the
work by pieces, one per rank, and the gathered results equal the one-rank results
exactly. The one-rank run (--write-reference) checks the results and saves them as
fixtures; the N-rank runs check that each rank computed only its part and compare.

Sampling: each rank's image covers only its slab of the grid's extent; the slabs put
together give the one-rank Distance values bit for bit. Meshing: each rank's mesh holds
a part of the triangles; all of them are the one-rank triangles. OpenVDB: each rank
builds part of the leaves, rank 0 writes one file whose tree (vdb_print) and voxel values
(read back with the plugin's reader) are the one-rank file's.
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import sdf_pv_mpi as M  # noqa: E402

import numpy  # noqa: E402
from paraview import simple  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--reference-dir", required=True)
p.add_argument("--write-reference", action="store_true")
p.add_argument("--ranks", type=int, required=True, help="the ranks mpiexec started")
p.add_argument("--vdb-print", help="vdb_print, for the OpenVDB comparison")
extra, _ = p.parse_known_args()
args = T.parse_args()
T.load_plugin(args.plugin)
fixtures = M.Fixtures(extra.reference_dir, extra.write_reference)

ranks = M.number_of_ranks()
print("ranks: %d" % ranks)
T.check(ranks == extra.ranks, "pvbatch runs on %d ranks, expected %d" % (ranks, extra.ranks))
T.check(ranks == 1 or not extra.write_reference, "the reference is a one-rank run")

scene = simple.SDFScene(FileName=args.scene)

# --- Sampling: slabs of the extent.
dims = [40, 36, 44]
sample = simple.SDFSample(Input=scene, SampleDimensions=dims)
sample.UpdatePipeline(0.0)
parts = M.pieces(sample, ranks)
counts = [p.GetNumberOfPoints() for p in parts]
print("sample points per rank: %s" % counts)
whole_points = dims[0] * dims[1] * dims[2]
if ranks > 1:
    for r, n in enumerate(counts):
        T.check(0 < n < whole_points,
                "rank %d sampled %d points of %d: not a piece" % (r, n, whole_points))
        e = M.image_extent(parts[r])
        T.check(e is not None and
                (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1) == n,
                "rank %d: extent %s does not match its %d points" % (r, e, n))
    # Slabs overlap in one plane of points at most: together they are not much more
    # than the whole grid, so no rank sampled the others' parts.
    T.check(sum(counts) < whole_points * 1.25,
            "the ranks sampled %d points together for a grid of %d" % (sum(counts), whole_points))
extent, origin, spacing, distance = M.assemble_image(parts, "Distance")
T.check(list(extent) == [0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1],
        "gathered extent %s" % extent)
T.check(distance.min() < 0 < distance.max(), "the distances do not change sign")
# The grid's placement exactly: ParaView's data information reduces the ranks' bounds
# as doubles (the pieces' own origins reach this script rounded, see sdf_pv_mpi.py).
fixtures.match("sample-bounds", numpy.array(sample.GetDataInformation().GetBounds()))
fixtures.match("sample-distance", distance.astype(numpy.float32))

# --- Meshing: block layers along z.
mesh = simple.SDFMesh(Input=scene, SampleDimensions=[48, 48, 48])
mesh.UpdatePipeline(0.0)
parts = M.pieces(mesh, ranks)
per_rank = [M.triangles(p) for p in parts]
counts = [len(t) for t in per_rank]
print("mesh triangles per rank: %s" % counts)
total = sum(counts)
T.check(total > 1000, "the mesh has %d triangles" % total)
if ranks > 1:
    T.check(all(n < total for n in counts), "one rank meshed everything: %s" % counts)
    T.check(sum(1 for n in counts if n > 0) >= 2, "fewer than two ranks meshed: %s" % counts)
gathered = numpy.concatenate(per_rank)
gathered = gathered[numpy.lexsort(gathered.T[::-1])]
fixtures.match("mesh-triangles", gathered)

# --- OpenVDB: leaves built by slabs, one file written by rank 0.
if hasattr(simple, "SDFOpenVDBLevelSetReader"):
    vdb = os.path.join(args.out, "mpi-%d.vdb" % ranks)
    if os.path.exists(vdb):
        os.remove(vdb)
    writer = simple.CreateWriter(vdb, scene)
    writer.VoxelSize = 0.03
    writer.UpdatePipeline(0.0)
    T.check(os.path.exists(vdb), "no %s written" % vdb)
    # Rank 0's statistics, as information properties.
    writer.UpdatePropertyInformation()
    leaves = writer.GetProperty("LeafCount").GetData()
    local = writer.GetProperty("LocalLeafCount").GetData()
    print("OpenVDB leaves: %d, built on rank 0: %d" % (leaves, local))
    T.check(leaves > 0, "the level set has no leaves")
    if ranks > 1:
        T.check(0 < local < leaves, "rank 0 built %d of %d leaves: not a piece" % (local, leaves))
    else:
        T.check(local == leaves, "one rank built %d of %d leaves" % (local, leaves))
    simple.Delete(writer)
    if extra.vdb_print:
        out = subprocess.run([extra.vdb_print, "-l", vdb], check=True, capture_output=True,
                             text=True).stdout.splitlines()
        start = [i for i, line in enumerate(out) if "Information about Tree" in line][0]
        end = [i for i, line in enumerate(out) if "unallocated nodes" in line][0]
        tree = [line.strip() for line in out[start:end + 1]]
        print("\n".join(tree))
        fixtures.match("vdb-tree", numpy.array(tree))
    reader = simple.SDFOpenVDBLevelSetReader(FileName=vdb)
    reader.UpdatePipeline()
    rextent, rorigin, rspacing, values = M.assemble_image(M.pieces(reader, ranks), "Distance")
    T.check(values.min() < 0 < values.max(), "the level set read back has no sign change")
    fixtures.match("vdb-grid", numpy.array(list(rextent) +
                                           list(reader.GetDataInformation().GetBounds())))
    fixtures.match("vdb-distance", values.astype(numpy.float32))
else:
    print("no OpenVDB in this build: the .vdb export is not tested")
print("OK")
