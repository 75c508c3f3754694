# Renders a contact scene's results with ParaView (run by pvbatch, see
# scripts/figure9, figure10, figure11): the deformed body (warped by its
# displacement, grey, the inverted cells red) and the obstacles (the PVD
# series BASE_obstacles.pvd, translucent blue), at every output time into
# FOLDER/frame_NNNN.png.
#
#   pvbatch render_scene.py RESULTS_FOLDER FRAMES_FOLDER CAMERA
#
# CAMERA: "px,py,pz;fx,fy,fz;ux,uy,uz;scale": the camera position, the
# focal point, the view-up direction and the parallel scale (half the
# height of the view, m), fixed for all frames.
import os
import sys

from paraview.simple import (
    ColorBy, Delete, GetActiveViewOrCreate, GetAnimationScene, PVDReader,
    Render, SaveScreenshot, Show, WarpByVector)

results, frames, camera = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(frames, exist_ok=True)
position, focal, up, scale = camera.split(";")
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [800, 600]
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 0

body = PVDReader(FileName=os.path.join(results, "solution.pvd"))
warped = WarpByVector(Input=body)
warped.Vectors = ["POINTS", "displacement"]
shown = Show(warped, view)
ColorBy(shown, ("POINTS", "inverted"))
lut = shown.LookupTable
lut.RGBPoints = [0.0, 0.75, 0.75, 0.72, 0.5, 0.75, 0.75, 0.72,
                 0.5001, 0.85, 0.1, 0.1, 1.0, 0.85, 0.1, 0.1]
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 1.0)
shown.SetScalarBarVisibility(view, False)
try:
    shown.Specular = 0.3
except AttributeError:
    pass

obstacles_file = os.path.join(results, "solution_obstacles.pvd")
if os.path.exists(obstacles_file):
    obstacles = PVDReader(FileName=obstacles_file)
    drawn = Show(obstacles, view)
    try:
        ColorBy(drawn, None)
    except RuntimeError:
        # Without obstacles the series holds empty meshes without arrays
        # (self-contact scenes): nothing to colour.
        pass
    drawn.DiffuseColor = [0.35, 0.5, 0.85]
    drawn.AmbientColor = [0.35, 0.5, 0.85]
    drawn.Opacity = 0.45

# The camera last (the first Show() in a view resets it to fit the data),
# and no reset at the first Render() either.
try:
    from paraview.simple import _DisableFirstRenderCameraReset
    _DisableFirstRenderCameraReset()
except ImportError:
    pass
view.CameraPosition = [float(x) for x in position.split(",")]
view.CameraFocalPoint = [float(x) for x in focal.split(",")]
view.CameraViewUp = [float(x) for x in up.split(",")]
view.CameraParallelProjection = 1
view.CameraParallelScale = float(scale)

times = list(body.TimestepValues) if body.TimestepValues else [0.0]
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
with open(os.path.join(frames, "times.txt"), "w") as listing:
    for n, t in enumerate(times):
        scene.AnimationTime = t
        view.ViewTime = t
        Render(view)
        name = "frame_%04d.png" % n
        SaveScreenshot(os.path.join(frames, name), view,
                       ImageResolution=[800, 600])
        listing.write("%s %.6g\n" % (name, t))
print("%d frames in %s" % (len(times), frames))
