"""The sdftrace Python package: build a scene, render it offscreen beside a polydata
actor, check the depth against geometry, import and export scene files, and run the
scene IO and filters."""
import math
import os
import unittest

from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkPolyDataMapper, vtkRenderWindow,
                                         vtkRenderer)
from vtkmodules.vtkCommonCore import vtkFloatArray
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factory)
import vtkmodules.vtkInteractionStyle  # noqa: F401

import sdftrace

# The parts this build leaves out (SDFTRACE_ENABLE_*=OFF), set by Testing/CMakeLists.txt.
DISABLED = set(filter(None, os.environ.get("SDFTRACE_DISABLED_PARTS", "").split(",")))


def require(test, part, name):
    """Skips the test in a build without `part`; fails where `part` is built, not wrapped."""
    if part in DISABLED:
        test.skipTest("built without " + part)
    if not hasattr(sdftrace, name):
        test.fail("the %s module is not wrapped" % part)


class PythonTest(unittest.TestCase):
    def test_nodes(self):
        s = sdftrace.vtkSDFSphere()
        s.SetRadius(2.0)
        s.SetCenter(0, 1, 0)
        self.assertAlmostEqual(s.FunctionValue((3, 1, 0)), 1.0, places=5)
        t = sdftrace.vtkSDFTwist()
        box = sdftrace.vtkSDFRoundedBox()
        box.SetSize(0.5, 2, 0.5)
        t.SetInput(box)
        self.assertTrue(t.SetParameterExpression("rate", 0, "sin(4*t)"))
        t.SetTime(0.3)
        self.assertAlmostEqual(t.GetRate(), math.sin(1.2), places=6)
        self.assertGreater(t.GetLocalLipschitz(), 1.0)
        self.assertFalse(s.SetParameter("radius", -1.0))  # refused, with a VTK error

    def test_typed_accessors(self):
        """Every parameter of these nodes has its typed Set/Get pair, named after it, which
        reads back what it set (vtkSDFFloatParameterMacro, vtkSDFVec3ParameterMacro)."""
        classes = ("vtkSDFBox", "vtkSDFCappedCylinder", "vtkSDFCapsule", "vtkSDFCone",
                   "vtkSDFCylinder", "vtkSDFEllipsoid", "vtkSDFHexPrism", "vtkSDFPlane",
                   "vtkSDFRoundedBox", "vtkSDFSphere", "vtkSDFTorus", "vtkSDFTranslate",
                   "vtkSDFRotate", "vtkSDFScale", "vtkSDFNonUniformScale", "vtkSDFBend",
                   "vtkSDFTwist", "vtkSDFRound", "vtkSDFOnion", "vtkSDFSmoothBoolean",
                   "vtkSDFBlend")
        unit = (0.48, 0.6, 0.64)  # positive and of length 1: valid for every constraint
        for name in classes:
            node = getattr(sdftrace, name)()
            self.assertGreater(node.GetNumberOfParameters(), 0, name)
            for i in range(node.GetNumberOfParameters()):
                key = node.GetParameterName(i)
                accessor = key[0].upper() + key[1:]
                setter = getattr(node, "Set" + accessor)
                getter = getattr(node, "Get" + accessor)
                if node.GetParameterSize(i) == 3:
                    setter(*unit)
                    value = [0.0, 0.0, 0.0]
                    getter(value)
                    for got, want in zip(value, unit):
                        self.assertAlmostEqual(got, want, places=6, msg=name + "." + key)
                else:
                    setter(0.25)
                    self.assertAlmostEqual(getter(), 0.25, places=6, msg=name + "." + key)

    def test_render_beside_mesh(self):
        sdf = sdftrace.vtkSDFSphere()
        sdf.SetRadius(1.0)
        mapper = sdftrace.vtkSDFMapper()
        mapper.SetSDF(sdf)
        actor = vtkActor()
        actor.SetMapper(mapper)
        mesh = vtkSphereSource()
        mesh.SetCenter(1.2, 0, 0)
        mesh.SetRadius(0.5)
        mesh_mapper = vtkPolyDataMapper()
        mesh_mapper.SetInputConnection(mesh.GetOutputPort())
        mesh_actor = vtkActor()
        mesh_actor.SetMapper(mesh_mapper)
        ren = vtkRenderer()
        ren.AddActor(actor)
        ren.AddActor(mesh_actor)
        win = vtkRenderWindow()
        win.SetOffScreenRendering(1)
        win.AddRenderer(ren)
        win.SetSize(120, 120)
        cam = ren.GetActiveCamera()
        cam.SetPosition(0, 0, 6)
        cam.SetFocalPoint(0, 0, 0)
        ren.ResetCameraClippingRange()
        win.Render()
        z = vtkFloatArray()
        win.GetZbufferData(0, 0, 119, 119, z)
        centre = z.GetValue(60 * 120 + 60)
        corner = z.GetValue(0)
        self.assertEqual(corner, 1.0)
        # The front of the unit sphere is 5 units from the eye: invert the projection.
        near, far = cam.GetClippingRange()
        ndc = 2.0 * centre - 1.0
        eye = 2.0 * near * far / (far + near - ndc * (far - near))
        self.assertAlmostEqual(eye, 5.0, delta=0.02)

    def test_scene_io(self):
        scene = sdftrace.vtkSDFScene()
        path = os.path.join(os.environ["SDFTRACE_SCENES_DIR"], "csg.json")
        self.assertTrue(scene.ReadFromFile(path), scene.GetLastError())
        self.assertIsNotNone(scene.GetSDF())
        self.assertIn('"position":[3.5,2.8,4.5]', scene.GetSection("camera"))
        default = sdftrace.vtkSDFDefaultScene.CreateScene()
        self.assertIsNotNone(default.GetSDF())
        bad = sdftrace.vtkSDFScene()
        self.assertFalse(bad.ReadFromString('{"sdf": {"type": "sphre"}}'))
        self.assertIn("/sdf", bad.GetLastError())

    def test_scene_error_is_str(self):
        """A file that is not UTF-8 gives an error str (its bytes as \\xNN), not bytes."""
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "latin1.json")
            with open(path, "wb") as f:
                f.write(b'{"sdf": {"type": "sph\xe9re"}}')
            scene = sdftrace.vtkSDFScene()
            self.assertFalse(scene.ReadFromFile(path))
            error = scene.GetLastError()
        self.assertIsInstance(error, str)
        self.assertIn(path + ": invalid JSON at byte 23", error)
        self.assertIn("last read: '\"sph\\xE9r'", error)

    def test_importer_error_is_str(self):
        """A scene file whose name is not UTF-8 gives importer and source errors as str,
        the name's bytes as \\xNN."""
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(os.fsencode(tmp), b"sc\xe8ne.json")
            with open(path, "wb") as f:
                f.write(b'{"sdf": {"type": "sphere"}, "camera": {"viewAngle": 200}}')
            importer = sdftrace.vtkSDFSceneImporter()
            importer.SetFileName(path)
            self.assertFalse(importer.ReadScene())
            error = importer.GetLastError()
            source = sdftrace.vtkSDFSceneSource()
            source.SetFileName(os.path.join(os.fsencode(tmp), b"missing\xe8.json"))
            source.Update()
            source_error = source.GetLastError()
        self.assertIsInstance(error, str)
        self.assertIn("sc\\xE8ne.json: /camera/viewAngle", error)
        self.assertIsInstance(source_error, str)
        self.assertIn("missing\\xE8.json: ", source_error)

    def test_import_export(self):
        """A scene file into a render window (vtkImporter) and back (vtkExporter)."""
        import json
        import tempfile
        path = os.path.join(os.environ["SDFTRACE_SCENES_DIR"], "csg.json")
        with open(path) as f:
            given = json.load(f)
        win = vtkRenderWindow()
        win.SetOffScreenRendering(1)
        importer = sdftrace.vtkSDFSceneImporter()
        importer.SetFileName(path)
        importer.SetRenderWindow(win)
        importer.Read()
        self.assertEqual(importer.GetLastError(), "")
        ren = importer.GetRenderer()
        cam = ren.GetActiveCamera()
        self.assertEqual(cam.GetPosition(), tuple(given["camera"]["position"]))
        self.assertEqual(list(win.GetSize()), given["render"]["size"])
        self.assertEqual(ren.GetActors().GetNumberOfItems(), 1 + len(given["props"]))
        self.assertEqual(importer.GetSDFMapper().GetColoringMode(), sdftrace.vtkSDFMapper.NODES)
        importer.UpdateTimeStep(2.0)
        self.assertEqual(importer.GetScene().GetSDF().GetTime(), 2.0)
        win.SetSize(64, 48)
        win.Render()
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "csg.json")
            exporter = sdftrace.vtkSDFSceneExporter()
            exporter.SetRenderWindow(win)
            exporter.SetFileName(out)
            exporter.Write()
            self.assertEqual(exporter.GetLastError(), "")
            with open(out) as f:
                written = json.load(f)
        self.assertEqual(written["time"], 2.0)
        self.assertEqual(written["render"]["size"], [64, 48])
        for section in ("camera", "material", "coloring", "props"):
            self.assertEqual(written[section], given[section], section)
        # A fault in a world section names its JSON pointer.
        bad = sdftrace.vtkSDFSceneImporter()
        scene = sdftrace.vtkSDFScene()
        self.assertTrue(scene.ReadFromString('{"sdf": {"type": "sphere"}, "camera": {"zoom": 2}}'))
        bad.SetScene(scene)
        self.assertFalse(bad.ReadScene())
        self.assertIn("/camera/zoom: unknown key", bad.GetLastError())

    def test_filters(self):
        require(self, "Filters", "vtkSDFSampler")
        sdf = sdftrace.vtkSDFSphere()
        sdf.SetRadius(1.0)
        sampler = sdftrace.vtkSDFSampler()
        sampler.SetSDF(sdf)
        sampler.SetModelBounds(-1.5, 1.5, -1.5, 1.5, -1.5, 1.5)
        sampler.SetSampleDimensions(17, 17, 17)
        sampler.Update()
        image = sampler.GetOutput()
        self.assertEqual(image.GetDimensions(), (17, 17, 17))
        values = image.GetPointData().GetArray(0)
        self.assertAlmostEqual(values.GetRange()[0], -1.0, places=4)

    def test_pipeline_filters(self):
        """Every filter of the pipeline path, each result checked against the analytic
        SDF: sources, CSG, transforms, sampling, meshing and its error, level sets."""
        require(self, "Filters", "vtkSDFPrimitiveSource")
        ball = sdftrace.vtkSDFPrimitiveSource()
        ball.SetNodeType("sphere")
        ball.SetRadius(1.0)
        cube = sdftrace.vtkSDFPrimitiveSource()
        cube.SetNodeType("box")
        cube.SetCenter(1.0, 0.0, 0.0)
        cube.SetSize(0.5, 0.5, 0.5)
        carved = sdftrace.vtkSDFCombine()
        carved.SetOperationToDifference()
        carved.AddInputConnection(ball.GetOutputPort())
        carved.AddInputConnection(cube.GetOutputPort())
        moved = sdftrace.vtkSDFTransformFilter()
        moved.SetOperationToTranslate()
        moved.SetTranslation(0.0, 2.0, 0.0)
        moved.SetInputConnection(carved.GetOutputPort())

        def sample(port):
            # The same 31^3 grid around the moved sphere for every SDF sampled here.
            s = sdftrace.vtkSDFSampler()
            s.SetInputConnection(port)
            s.SetModelBounds(-1.5, 1.5, 0.5, 3.5, -1.5, 1.5)
            s.SetSampleDimensions(31, 31, 31)
            s.Update()
            return s

        # Sampling takes the SDF from its input: the carved, moved sphere.
        sampler = sample(moved.GetOutputPort())
        image = sampler.GetOutput()
        distance = image.GetPointData().GetArray("Distance")

        def value_at(x, y, z):
            return distance.GetValue(image.FindPoint(x, y, z))

        self.assertAlmostEqual(value_at(-1.0, 2.0, 0.0), 0.0, places=4)  # on the sphere
        self.assertAlmostEqual(value_at(0.0, 2.0, 0.0), -0.5, places=4)  # the cube's face
        self.assertGreater(value_at(0.9, 2.0, 0.0), 0.0)  # carved out

        # Meshing and the mesh's error against the same SDF.
        mesher = sdftrace.vtkSDFMesher()
        mesher.SetInputConnection(moved.GetOutputPort())
        mesher.SetSampleDimensions(48, 48, 48)
        accuracy = sdftrace.vtkSDFMeshAccuracy()
        accuracy.SetInputConnection(mesher.GetOutputPort())
        exact = sdftrace.vtkSDFTranslate()
        difference = sdftrace.vtkSDFBoolean()
        difference.SetOperationToDifference()
        sphere = sdftrace.vtkSDFSphere()
        sphere.SetRadius(1.0)
        box = sdftrace.vtkSDFBox()
        box.SetCenter(1.0, 0.0, 0.0)
        box.SetSize(0.5, 0.5, 0.5)
        difference.AddChild(sphere)
        difference.AddChild(box)
        exact.SetOffset(0.0, 2.0, 0.0)
        exact.SetInput(difference)
        accuracy.SetSDF(exact)
        accuracy.Update()
        self.assertGreater(mesher.GetOutput().GetNumberOfPolys(), 1000)
        self.assertEqual(accuracy.GetBoundaryEdges(), 0)
        # The grid spans the SDF's box (about 2.2 units) in 47 cells: marching cubes errs
        # by a fraction of a cell, most at the creases the difference cuts.
        voxel = 2.2 / 47
        self.assertLess(accuracy.GetMaxDistanceError(), 0.5 * voxel)
        self.assertLess(accuracy.GetRMSDistanceError(), 0.05 * voxel)

        # A scene from JSON text, and an image of distances back into an SDF.
        scene = sdftrace.vtkSDFSceneSource()
        scene.SetSceneText(sdftrace.vtkSDFDefaultScene.GetJSON())
        scene_sampler = sdftrace.vtkSDFSampler()
        scene_sampler.SetInputConnection(scene.GetOutputPort())
        scene_sampler.SetSampleDimensions(12, 12, 12)
        scene_sampler.Update()
        lo, hi = scene_sampler.GetOutput().GetPointData().GetArray("Distance").GetRange()
        self.assertLess(lo, 0.0)
        self.assertGreater(hi, 0.0)
        level = sdftrace.vtkSDFLevelSetFilter()
        level.SetInputConnection(sampler.GetOutputPort())
        again = sample(level.GetOutputPort()).GetOutput().GetPointData().GetArray("Distance")
        worst = max(abs(again.GetValue(i) - distance.GetValue(i))
                    for i in range(distance.GetNumberOfTuples()))
        self.assertLess(worst, 1e-4)  # the grid's own points give its values back

    def test_particles(self):
        require(self, "Particles", "vtkSDFParticleFilter")
        floor = sdftrace.vtkSDFPlane()
        balls = sdftrace.vtkSDFParticleFilter()
        balls.SetSDF(floor)
        balls.SetUseGPU(False)
        balls.SetNumberOfParticles(200)
        balls.SetEmitterBounds(-1.0, 1.0, 0.5, 1.0, -1.0, 1.0)
        balls.SetRadiusRange(0.05, 0.05)
        balls.SetTimeStep(0.01)
        balls.SetNumberOfTimeSteps(100)
        balls.UpdateTimeStep(1.0)
        out = balls.GetOutput()
        self.assertEqual(out.GetNumberOfPoints(), 200)
        for name in ("Velocity", "Radius", "Id"):
            self.assertIsNotNone(out.GetPointData().GetArray(name), name)
        heights = [out.GetPoint(i)[1] for i in range(200)]
        # After 1 s the balls have fallen onto the plane y = 0 and rest on it.
        self.assertGreater(min(heights), 0.05 - 1e-4)
        self.assertLess(max(heights), 0.5)

    def test_openvdb(self):
        require(self, "OpenVDB", "vtkSDFOpenVDBWriter")
        import tempfile
        sphere = sdftrace.vtkSDFSphere()
        sphere.SetRadius(1.0)
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "sphere.vdb")
            writer = sdftrace.vtkSDFOpenVDBWriter()
            writer.SetSDF(sphere)
            writer.SetVoxelSize(0.05)
            writer.SetFileName(path)
            self.assertEqual(writer.Write(), 1)
            reader = sdftrace.vtkSDFOpenVDBReader()
            reader.SetFileName(path)
            reader.Update()
            grid = reader.GetSDF()
            self.assertIsNotNone(grid)
            self.assertAlmostEqual(grid.EvaluateFunction(1.0, 0.0, 0.0), 0.0, places=3)
            self.assertAlmostEqual(grid.EvaluateFunction(0.0, 0.9, 0.0), -0.1, places=3)


if __name__ == "__main__":
    unittest.main(verbosity=2)
