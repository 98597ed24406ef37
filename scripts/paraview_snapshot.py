# pvbatch script of scripts/paraview_snapshot.sh: one frame of a run's frames.xmf as a PNG, the grains
# as spheres of their radius coloured by temperature (by speed without conduction) and the force chains,
# the contacts whose normal force is above the frame's mean <F>, drawn over them as dark lines.
# Usage: pvbatch paraview_snapshot.py FRAMES_XMF FRAME PNG   (FRAME: index from 0, negative from the end)
import sys

from paraview.simple import (ColorBy, ExtractBlock, GetActiveViewOrCreate, GetColorTransferFunction,
                             GetScalarBar, Glyph, Render, SaveScreenshot, Show, Threshold, Transform, XDMFReader, servermanager)

xmf, frame, png = sys.argv[1], int(sys.argv[2]), sys.argv[3]
reader = XDMFReader(FileNames=[xmf])
times = list(reader.TimestepValues) or [0.0]
if not -len(times) <= frame < len(times):
    sys.exit(f"{xmf}: frame {frame} is not one of its {len(times)} frames")
t = times[frame]
grains = ExtractBlock(Input=reader, Selectors=["/Root/grains"])
contacts = ExtractBlock(Input=reader, Selectors=["/Root/contacts"])
grains.UpdatePipeline(t)
contacts.UpdatePipeline(t)
g = servermanager.Fetch(grains).GetBlock(0)
c = servermanager.Fetch(contacts).GetBlock(0)
points = g.GetNumberOfPoints()
lines = c.GetNumberOfCells() if c is not None else 0
forces = c.GetCellData().GetArray("normal_force") if lines else None
mean_force = sum(forces.GetValue(k) for k in range(lines)) / lines if lines else 0.0  # [N]
chains = sum(1 for k in range(lines) if forces.GetValue(k) > mean_force) if lines else 0
bounds = g.GetBounds()
r_max = g.GetPointData().GetArray("radius").GetRange()[1]  # [m]
flat = bounds[5] - bounds[4] < 1e-12  # a 2D bed: every centre at z = 0
has_temperature = g.GetPointData().GetArray("temperature") is not None

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1200, 1000]
view.UseColorPaletteForBackground = 0
view.Background = [1.0, 1.0, 1.0]
view.OrientationAxesVisibility = 0
view.ViewTime = t
spheres = Glyph(Input=grains, GlyphType="Sphere")
spheres.ScaleArray = ["POINTS", "radius"]
spheres.ScaleFactor = 2.0  # the sphere glyph has radius 0.5
spheres.GlyphMode = "All Points"
spheres.GlyphType.ThetaResolution = 24
spheres.GlyphType.PhiResolution = 24
shown = Show(spheres, view)
if has_temperature:
    ColorBy(shown, ("POINTS", "temperature"))
else:
    ColorBy(shown, ("POINTS", "velocity", "Magnitude"))
shown.SetScalarBarVisibility(view, True)
colours = GetColorTransferFunction("temperature" if has_temperature else "velocity")
colours.ApplyPreset("Cool to Warm", True)
spheres.UpdatePipeline(t)
shown.RescaleTransferFunctionToDataRange(False, True)  # this frame's range, not the first frame's
bar = GetScalarBar(colours, view)
bar.Title = "temperature [K]" if has_temperature else "speed [m/s]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
bar.RangeLabelFormat = "%-#.4g"
bar.AutomaticLabelFormat = 0
bar.LabelFormat = "%-#.4g"
if not flat:
    shown.Opacity = 0.35  # a 3D bed: the chains run inside it
if chains:
    strong = Threshold(Input=contacts, Scalars=["CELLS", "normal_force"], LowerThreshold=mean_force,
                       UpperThreshold=1e300)
    front = Transform(Input=strong)  # in a 2D bed, in front of the spheres seen from +z
    front.Transform.Translate = [0.0, 0.0, 1.5 * r_max if flat else 0.0]
    drawn = Show(front, view)
    drawn.ColorArrayName = [None, ""]
    drawn.AmbientColor = drawn.DiffuseColor = [0.1, 0.1, 0.1]
    drawn.LineWidth = 3.0
    drawn.RenderLinesAsTubes = 1
view.ResetCamera()
if flat:
    view.CameraPosition = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, 1.0]
    view.CameraFocalPoint = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.ResetCamera()
Render(view)
SaveScreenshot(png, view, ImageResolution=[1200, 1000])
print(f"frame {frame} t = {t:g} s: points {points} lines {lines} chains {chains} above <F> = {mean_force:.6g} N")
print(f"wrote {png}")
