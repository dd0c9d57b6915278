"""Shared by the MPI tests of the SDFTrace plugin (test_mpi_split.py, test_particles.py):
the number of ranks, each rank's own piece of a proxy's output, the gathered whole, and
the fixtures a one-rank run writes for the N-rank runs to compare with.

pvbatch runs the script on rank 0 only; the pipeline executes on every rank with
piece = rank. servermanager.Fetch(proxy, r) brings rank r's piece, unmerged, to rank 0,
which is how these tests see what each rank computed.
"""
import os

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy

import sdf_pv_test as T


def number_of_ranks():
    from paraview.modules.vtkRemotingCore import vtkProcessModule
    return vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()


def pieces(proxy, ranks):
    """Each rank's own output of proxy (a list of data objects, rank order)."""
    from paraview.simple import servermanager
    if ranks == 1:
        return [servermanager.Fetch(proxy)]
    return [servermanager.Fetch(proxy, r) for r in range(ranks)]


def image_extent(image):
    e = image.GetExtent()
    return e if e[0] <= e[1] and e[2] <= e[3] and e[4] <= e[5] else None


def assemble_image(parts, name):
    """The whole image from the pieces of an image: (whole extent, origin, spacing, values
    in VTK order). Points shared by neighbouring pieces must agree exactly."""
    extents = [image_extent(p) for p in parts if p.GetNumberOfPoints() > 0]
    T.check(extents, "no rank has any point")
    whole = [min(e[0] for e in extents), max(e[1] for e in extents),
             min(e[2] for e in extents), max(e[3] for e in extents),
             min(e[4] for e in extents), max(e[5] for e in extents)]
    dims = [whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1]
    values = numpy.full((dims[2], dims[1], dims[0]), numpy.nan, dtype=numpy.float64)
    origin = spacing = None
    # Rank 0's piece first: it reaches the script without a transfer.
    for p in sorted(parts, key=lambda q: q is not parts[0]):
        e = image_extent(p)
        if e is None or p.GetNumberOfPoints() == 0:
            continue
        if origin is None:
            origin, spacing = p.GetOrigin(), p.GetSpacing()
        # Fetch moves other ranks' pieces in VTK's legacy format, which prints origin and
        # spacing with 6 significant digits (the arrays travel in binary, exactly).
        T.check(numpy.allclose(p.GetOrigin(), origin, rtol=1e-5, atol=1e-6) and
                numpy.allclose(p.GetSpacing(), spacing, rtol=1e-5, atol=0),
                "pieces disagree on the grid: %s %s vs %s %s"
                % (p.GetOrigin(), p.GetSpacing(), origin, spacing))
        a = vtk_to_numpy(p.GetPointData().GetArray(name)).astype(numpy.float64)
        a = a.reshape(e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
        sl = (slice(e[4] - whole[4], e[5] - whole[4] + 1),
              slice(e[2] - whole[2], e[3] - whole[2] + 1),
              slice(e[0] - whole[0], e[1] - whole[0] + 1))
        old = values[sl]
        shared = ~numpy.isnan(old)
        T.check(numpy.array_equal(old[shared], a[shared]),
                "%s: neighbouring pieces differ where they overlap" % name)
        values[sl] = a
    T.check(not numpy.isnan(values).any(), "%s: the pieces leave holes" % name)
    return whole, origin, spacing, values


def triangles(polydata):
    """The triangles of polydata as an (n, 9) array of vertex coordinates, each triangle
    turned (keeping its orientation) to start at its smallest vertex, rows sorted: equal
    for meshes with the same triangles whatever their point numbering."""
    if polydata.GetNumberOfPolys() == 0:
        return numpy.zeros((0, 9))
    pts = vtk_to_numpy(polydata.GetPoints().GetData()).astype(numpy.float64)
    polys = polydata.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    T.check(numpy.all(numpy.diff(offsets) == 3), "the mesh has cells other than triangles")
    conn = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
    tri = pts[conn]  # (n, 3 vertices, 3 coordinates)
    keys = tri[:, :, 0] * 1e6 + tri[:, :, 1] * 1e3 + tri[:, :, 2]
    first = numpy.argmin(keys, axis=1)
    order = (first[:, None] + numpy.arange(3)[None, :]) % 3
    tri = numpy.take_along_axis(tri, order[:, :, None], axis=1).reshape(-1, 9)
    return tri[numpy.lexsort(tri.T[::-1])]


class Fixtures:
    """Arrays of a one-rank run (--reference-dir DIR --write-reference), which the
    N-rank runs (--reference-dir DIR) must equal exactly."""

    def __init__(self, folder, write):
        self.folder = folder
        self.write = write
        os.makedirs(folder, exist_ok=True)

    def match(self, name, array):
        path = os.path.join(self.folder, name + ".npy")
        array = numpy.asarray(array)
        if self.write:
            numpy.save(path, array)
            print("%s: fixture written (%s)" % (name, array.shape))
            return
        T.check(os.path.exists(path), "missing fixture %s: run the one-rank test first" % path)
        ref = numpy.load(path)
        T.check(ref.shape == array.shape,
                "%s: shape %s, the one-rank run had %s" % (name, array.shape, ref.shape))
        if not numpy.array_equal(ref, array):
            if array.dtype.kind in "fiu":
                T.fail("%s: differs from the one-rank run (largest difference %g)"
                       % (name, float(numpy.abs(ref.astype(numpy.float64) - array).max())))
            T.fail("%s: differs from the one-rank run:\n%s\nvs\n%s" % (name, array, ref))
        print("%s: equals the one-rank run exactly (%s)" % (name, array.shape))
