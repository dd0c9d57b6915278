"""pvbatch under an X server that resets when its last client leaves (Xvfb without
-noreset, as `xvfb-run -a` starts it): once the plugin is loaded, render windows may be
opened and closed one after the other without the server resetting in between, which
makes VTK abort ("bad X server connection"). The plugin holds one X connection in every
process that loads it (Plugin/ParaView/Representation/vtkSDFXDisplayHold.cxx).

Run by CTest as sdftrace.paraview.mpi.xreset: xvfb-run (no -noreset) mpiexec -np 2
pvbatch mpi_xreset.py --plugin SDFTrace.so. Imports nothing that opens X itself
(sdf_pv_test holds a connection of its own, which would hide the plugin's).
"""
import argparse
import sys

from paraview.simple import LoadPlugin
from vtkmodules.vtkRenderingCore import vtkRenderWindow
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL render window)

p = argparse.ArgumentParser()
p.add_argument("--plugin", required=True)
p.add_argument("--windows", type=int, default=40)
args, _ = p.parse_known_args()
LoadPlugin(args.plugin, remote=False)

# Each window opens its own X connection and closes it in Finalize(); without a held
# connection each close leaves the server without clients, and about one open in six
# (measured on the development VM) arrives during the reset.
for i in range(args.windows):
    w = vtkRenderWindow()
    w.SetOffScreenRendering(1)
    w.SetSize(8, 8)
    w.Render()
    w.Finalize()
    del w
print("%d render windows opened and closed" % args.windows)
print("OK")
sys.stdout.flush()
