# Renders a unifsi run with ParaView, without a window:
#   pvbatch studies/render_paraview.py RUN_DIR FIELD OUT.png [SCALE [TIME]]
# (on a machine without a display: xvfb-run -a pvbatch ...).  Opens
# RUN_DIR/fields.pvd (the time series), goes to TIME (default: its last), warps the
# undeformed nodes by the point displacement D times SCALE (Warp By Vector),
# colours the cells by FIELD (sxx, p, vonmises, ...) and saves OUT.png.
import sys
from paraview.simple import (PVDReader, WarpByVector, Show, ColorBy, GetActiveViewOrCreate, GetAnimationScene,
                             GetColorTransferFunction, ResetCamera, SaveScreenshot)

run, field, out = sys.argv[1], sys.argv[2], sys.argv[3]
scale = float(sys.argv[4]) if len(sys.argv) > 4 else 1.0
time = float(sys.argv[5]) if len(sys.argv) > 5 else None
reader = PVDReader(FileName=run + "/fields.pvd")
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
steps = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
scene.AnimationTime = min(steps, key=lambda t: abs(t - time)) if time is not None else steps[-1]
warp = WarpByVector(Input=reader)
warp.Vectors = ["POINTS", "D"]
warp.ScaleFactor = scale
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1000, 500]
shown = Show(warp, view)
shown.SetRepresentationType("Surface With Edges")
ColorBy(shown, ("CELLS", field))
shown.RescaleTransferFunctionToDataRange(True, False)
shown.SetScalarBarVisibility(view, True)
GetColorTransferFunction(field).ApplyPreset("Cool to Warm", True)
view.InteractionMode = "2D"
ResetCamera(view)
view.GetActiveCamera().Zoom(1.6)
SaveScreenshot(out, view, ImageResolution=[1000, 500])
print("render_paraview: %d time steps, shown t = %g s, wrote %s" % (len(reader.TimestepValues), scene.AnimationTime, out))
