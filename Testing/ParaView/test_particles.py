"""pvbatch: the "SDF Particles" proxy on the default scene. Its time steps reach the
animation; after a few steps the balls carry Velocity, Radius and Id, have fallen, and
none has sunk into the SDF (the distance at each centre, probed from an SDF Sample of the
scene, stays positive). The CPU path's state after the steps is saved as a fixture
(--write-reference) or, under mpiexec -np N, compared with it: each rank simulates its
share of the balls (about 1/N) and the balls of all ranks together equal the one-rank
balls, bit for bit.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sdf_pv_test as T  # noqa: E402
import sdf_pv_mpi as M  # noqa: E402

import numpy  # noqa: E402
from paraview import simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

p = argparse.ArgumentParser()
p.add_argument("--reference-dir", required=True)
p.add_argument("--write-reference", action="store_true")
p.add_argument("--ranks", type=int, required=True)
extra, _ = p.parse_known_args()
args = T.parse_args()
T.load_plugin(args.plugin)
fixtures = M.Fixtures(extra.reference_dir, extra.write_reference)
ranks = M.number_of_ranks()
T.check(ranks == extra.ranks, "pvbatch runs on %d ranks, expected %d" % (ranks, extra.ranks))

BALLS = 300
STEPS = 20
DT = 1.0 / 30.0
scene = simple.SDFScene()  # the embedded default scene
scene.UpdatePipeline(0.0)


def particles(use_gpu):
    return simple.SDFParticles(Input=scene, NumberOfParticles=BALLS, NumberOfTimeSteps=STEPS,
                               TimeStep=DT, SubSteps=2, RandomSeed=7,
                               # just above the top of the default scene's column
                               EmitterBounds=[-2.5, 2.5, 20.9, 21.5, -2.5, 2.5],
                               RadiusRange=[0.25, 0.35], UseGPU=use_gpu)


def arrays(polydata):
    pd = polydata.GetPointData()
    out = {"Points": vtk_to_numpy(polydata.GetPoints().GetData())}
    for name, comps in (("Velocity", 3), ("Radius", 1), ("Id", 1)):
        a = pd.GetArray(name)
        T.check(a is not None, "no %s array" % name)
        T.check(a.GetNumberOfComponents() == comps, "%s has %d components" % (name, comps))
        out[name] = vtk_to_numpy(a)
    return out


def merged(parts):
    """The ranks' pieces as one polydata."""
    if len(parts) == 1:
        return parts[0]
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    append = vtkAppendPolyData()
    for q in parts:
        append.AddInputData(q)
    append.Update()
    return append.GetOutput()


def run(proxy):
    """The balls at step 0 and at step STEPS (all ranks' pieces checked)."""
    times = list(proxy.TimestepValues)
    T.check(len(times) == STEPS + 1, "%d time steps advertised, expected %d"
            % (len(times), STEPS + 1))
    T.check(abs(times[1] - DT) < 1e-12 and abs(times[-1] - STEPS * DT) < 1e-9,
            "time steps %s" % times[:3])
    states = []
    for t in (times[0], times[-1]):
        proxy.UpdatePipeline(t)
        parts = M.pieces(proxy, ranks)
        counts = [q.GetNumberOfPoints() for q in parts]
        print("t = %g: balls per rank %s" % (t, counts))
        T.check(sum(counts) == BALLS, "%d balls on the ranks, expected %d" % (sum(counts), BALLS))
        T.check(all(abs(n - BALLS / ranks) <= 1 for n in counts), "uneven shares: %s" % counts)
        states.append(merged(parts))
    return states


if ranks == 1:
    gpu = particles(1)
    for prop in ("Input", "Seeds", "NumberOfParticles", "EmitterShape", "EmitterBounds",
                 "EmitterCenter", "EmitterRadius", "RadiusRange", "RandomSeed",
                 "InitialVelocity", "Gravity", "NumberOfTimeSteps", "TimeStep", "SubSteps",
                 "Restitution", "Friction", "Damping", "PushOutIterations", "UseGPU",
                 "AnimateSDF", "TimestepValues", "TimeRange"):
        T.check(prop in gpu.ListProperties(), "SDF Particles has no property " + prop)
    # The animation sees the particle times.
    keeper = simple.GetTimeKeeper()
    keeper_times = list(keeper.TimestepValues)
    T.check(all(any(abs(k - t) < 1e-12 for k in keeper_times) for t in gpu.TimestepValues),
            "the animation's time keeper lacks the particle times")
    animation = simple.GetAnimationScene()
    animation.UpdateAnimationUsingDataTimeSteps()
    animation.AnimationTime = 5 * DT
    T.check(abs(keeper.Time - 5 * DT) < 1e-12, "animation time not passed to the time keeper")
    start, end = (arrays(s) for s in run(gpu))
    T.check(numpy.array_equal(numpy.sort(end["Id"]), numpy.arange(BALLS)), "Ids are not 0..n-1")
    T.check(numpy.all((end["Radius"] >= 0.25 - 1e-6) & (end["Radius"] <= 0.35 + 1e-6)),
            "radii outside RadiusRange")
    fall = start["Points"][:, 1].mean() - end["Points"][:, 1].mean()
    print("mean fall: %g" % fall)
    T.check(fall > 0.2, "the balls did not fall (%g)" % fall)
    # The distance at each centre that lies inside the sampled box, trilinear from a
    # fine sample: no ball may be inside the SDF.
    sample = simple.SDFSample(Input=scene, SampleDimensions=[64, 128, 64])
    probe = simple.ResampleWithDataset(SourceDataArrays=sample, DestinationMesh=gpu,
                                       PassPointArrays=1)
    probe.UpdatePipeline(STEPS * DT)
    probed = simple.servermanager.Fetch(probe)
    d = vtk_to_numpy(probed.GetPointData().GetArray("Distance"))
    valid = vtk_to_numpy(probed.GetPointData().GetArray("vtkValidPointMask")) != 0
    r = vtk_to_numpy(probed.GetPointData().GetArray("Radius"))
    near = valid & (d < 3 * r)
    print("balls in the sampled box: %d, near a surface: %d, smallest distance %g"
          % (valid.sum(), near.sum(), d[valid].min()))
    T.check(valid.sum() > BALLS // 4, "too few balls in the sampled box")
    T.check(near.sum() > 0, "no ball reached a surface")
    T.check(d[valid].min() > 0.0, "a ball sank into the SDF (distance %g)" % d[valid].min())
    simple.Delete(probe)
    simple.Delete(sample)
    # The properties reach the filter: without gravity resting balls stay where they are.
    still = particles(0)
    still.Gravity = [0.0, 0.0, 0.0]
    a, b = (arrays(q) for q in run(still))
    T.check(numpy.array_equal(a["Points"], b["Points"]), "balls moved without gravity")
    simple.Delete(still)

# The CPU path: the fixture of the one-rank run, compared under MPI.
cpu = particles(0)
start, end = (arrays(s) for s in run(cpu))
order = numpy.argsort(end["Id"])
for name in ("Points", "Velocity", "Radius", "Id"):
    fixtures.match("particles-" + name, end[name][order])
print("OK")
