"""The sdftrace Python package: build a scene, render it offscreen beside a polydata
actor, check the depth against geometry, and run the scene IO and filters."""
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
        self.assertGreater(t.GetLipschitz(), 1.0)
        self.assertFalse(s.SetParameter("radius", -1.0))  # refused, with a VTK error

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
        default = sdftrace.vtkSDFDefaultScene.CreateScene()
        self.assertIsNotNone(default.GetSDF())
        bad = sdftrace.vtkSDFScene()
        self.assertFalse(bad.ReadFromString('{"sdf": {"type": "sphre"}}'))
        self.assertIn("/sdf", bad.GetLastError())

    def test_filters(self):
        if not hasattr(sdftrace, "vtkSDFSampler"):
            self.fail("the Filters module is not wrapped")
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


if __name__ == "__main__":
    unittest.main(verbosity=2)
