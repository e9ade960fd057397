"""pvpython script: the last snapshot of an XDMF sidecar, read by one of ParaView's readers, rendered to a PNG.

    pvpython pv_render.py run.xdmf out.png [XDMFReader|Xdmf3ReaderS]

Prints "points N cells C frames F bounds x0 x1 y0 y1 z0 z1" on the last line for the test to check.
"""

import sys

import paraview.simple as pv

src, png = sys.argv[1], sys.argv[2]
kind = sys.argv[3] if len(sys.argv) > 3 else "XDMFReader"
# The legacy reader names its file list FileNames, the Xdmf3 readers FileName.
reader = pv.XDMFReader(FileNames=[src]) if kind == "XDMFReader" else getattr(pv, kind)(FileName=[src])
steps = reader.TimestepValues  # a bare number for a single frame (init.xdmf)
times = list(steps) if hasattr(steps, "__len__") else [steps]
reader.UpdatePipeline(times[-1])
view = pv.CreateView("RenderView")
view.ViewSize = [800, 600]
view.ViewTime = times[-1]
view.OrientationAxesVisibility = 0
shown = pv.Show(reader, view)
shown.SetRepresentationType("Points")
shown.PointSize = 8
shown.RenderPointsAsSpheres = 1
pv.ColorBy(shown, ("POINTS", "velocity", "X"))
shown.RescaleTransferFunctionToDataRange(True)
view.CameraPosition = [2.0, -1.6, 1.0]
view.CameraFocalPoint = [0.25, 0.25, 0.25]
view.CameraViewUp = [0, 0, 1]
view.ResetCamera()
pv.Render(view)
pv.SaveScreenshot(png, view, ImageResolution=[800, 600])
info = reader.GetDataInformation()
bounds = " ".join(f"{b:.9g}" for b in info.GetBounds())
print(f"points {info.GetNumberOfPoints()} cells {info.GetNumberOfCells()} frames {len(times)} bounds {bounds}")
