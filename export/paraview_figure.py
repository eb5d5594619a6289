# SPDX-License-Identifier: MIT
# A figure of one exported state drawn by ParaView itself (pvbatch), from the
# files of `ovaldem export --format vtk`: the elements as Tensor Glyphs of
# their shape tensor (R diag(a, b, b) R^T, so a unit-diameter sphere scaled by
# 2 becomes the true ellipse), coloured by the horizontal displacement, and
# the contacts as tubes whose width follows the normal force up to a cap of
# three times the mean, as in `ovaldem render --forces`.
#
#   bash build.sh paraview EXPORT_DIR OUT.png [STEM]
#   (pvbatch paraview_figure.py EXPORT_DIR OUT.png [STEM], under xvfb-run)
#
# STEM is a state's file stem (e.g. state_00030); the last state by default.
import glob
import os
import sys

from paraview.simple import (CellDatatoPointData, Calculator, ColorBy, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetScalarBar, SaveScreenshot, Show, TensorGlyph,
                             Text, Transform, Tube, XMLPolyDataReader, servermanager)

FORCE_CAP_OF_MEAN = 3.0    # render/figure.cpp kForceCapOfMean
FORCE_WIDTH = 0.3          # mean diameters at the cap, render/figure.cpp kForceWidth
WIDTH_PX = 800


def die(message):
    print("paraview_figure: " + message, file=sys.stderr)
    sys.exit(1)


def values(data, name):
    a = data.GetArray(name)
    if a is None:
        die(f"no array '{name}' in the export (made by an older ovaldem?)")
    return [a.GetValue(k) for k in range(a.GetNumberOfTuples())]


def field(reader, name):
    return servermanager.Fetch(reader).GetFieldData().GetArray(name).GetValue(0)


if len(sys.argv) not in (3, 4):
    die("usage: pvbatch paraview_figure.py EXPORT_DIR OUT.png [STEM]")
export_dir, out = sys.argv[1], sys.argv[2]
stems = sorted(os.path.basename(f)[:-len(".elements.vtp")] for f in glob.glob(os.path.join(export_dir, "*.elements.vtp")))
if not stems:
    die(f"{export_dir}: no *.elements.vtp (write one with ovaldem export --format vtk)")
stem = sys.argv[3] if len(sys.argv) == 4 else stems[-1]
if stem not in stems:
    die(f"{export_dir}: no state '{stem}' (it has {stems[0]} .. {stems[-1]})")
path = os.path.join(export_dir, stem)

elements = XMLPolyDataReader(FileName=[path + ".elements.vtp"])
contacts = XMLPolyDataReader(FileName=[path + ".contacts.vtp"])
plates = XMLPolyDataReader(FileName=[path + ".plates.vtp"])

element_data = servermanager.Fetch(elements).GetPointData()
a, b = values(element_data, "semi_major"), values(element_data, "semi_minor")
mean_diameter = sum(2 * (ai * bi) ** 0.5 for ai, bi in zip(a, b)) / len(a)
contact_data = servermanager.Fetch(contacts).GetCellData()
# The cap is three times the mean normal force of the element pairs (j >= 0;
# plate contacts have j < 0), as in render/figure.cpp.
pairs = [f for f, j in zip(values(contact_data, "normal_force"), values(contact_data, "j")) if j >= 0]
cap = FORCE_CAP_OF_MEAN * sum(pairs) / max(1, len(pairs))

# Elements: glyphs of the shape tensor, flattened so that the contacts drawn
# above them are not hidden inside the ellipsoids.
ux = Calculator(Input=elements, ResultArrayName="ux_mm", Function="displacement_X*1000")
glyphs = TensorGlyph(Input=ux, GlyphType="Sphere")
glyphs.Tensors = ["POINTS", "shape"]
glyphs.ExtractEigenvalues = 1
glyphs.ScaleFactor = 2  # the sphere's diameter is 1: eigenvalues are semi-axes
glyphs.ColorGlyphs = 1
glyphs.Scalars = ["POINTS", "ux_mm"]
glyphs.Colorby = "input scalars"
glyphs.GlyphType.ThetaResolution = 48
glyphs.GlyphType.PhiResolution = 16
ux.UpdatePipeline()
ux_max = ux.GetPointDataInformation().GetArray("ux_mm").GetRange()[1]
flat = Transform(Input=glyphs)
flat.Transform.Scale = [1, 1, 0.01]

# Contacts: tubes of radius (width / 2) min(1, fn / cap), centre to centre
# (periodic contacts to the image), as render/figure.cpp draws them.
radius = Calculator(Input=CellDatatoPointData(Input=contacts), ResultArrayName="radius",
                    Function="min(normal_force/%r,1)*%r" % (cap, 0.5 * FORCE_WIDTH * mean_diameter))
tubes = Tube(Input=radius, Scalars=["POINTS", "radius"], VaryRadius="By Absolute Scalar", NumberofSides=8)
above = Transform(Input=tubes)
above.Transform.Translate = [0, 0, 2 * max(b)]
plate_tubes = Tube(Input=plates, Radius=0.3 * mean_diameter, NumberofSides=8)

plates.UpdatePipeline()
x0, x1, y0, y1 = plates.GetDataInformation().GetBounds()[:4]
height_px = int(WIDTH_PX * 1.1 * (y1 - y0) / (1.6 * (x1 - x0)))

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [WIDTH_PX, height_px]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
view.OrientationAxesVisibility = 0

shown = Show(flat, view)
ColorBy(shown, ("POINTS", "ux_mm"))
shown.LookupTable = GetColorTransferFunction("ux_mm")
shown.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
shown.SetScalarBarVisibility(view, True)
bar = GetScalarBar(shown.LookupTable, view)
bar.Title = "ux [mm]"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.AddRangeLabels = 0
bar.UseCustomLabels = 1
step = 5 if ux_max > 10 else 1
bar.CustomLabels = [step * k for k in range(int(ux_max / step) + 1)]
bar.LabelFormat = "%.0f"
bar.WindowLocation = "Any Location"
bar.Position = [0.82, 0.25]
bar.ScalarBarLength = 0.5

for source, colour in ((above, [0.1, 0.1, 0.1]), (plate_tubes, [0.4, 0.4, 0.4])):
    d = Show(source, view)
    d.ColorArrayName = ["POINTS", ""]
    d.DiffuseColor = d.AmbientColor = colour

title = Text(Text="%s   gamma = %.1f %%   (pvbatch: Tensor Glyph of shape; tubes by normal force, cap %.2f kN)"
             % (stem, 100 * field(elements, "gamma"), cap / 1000))
t = Show(title, view)
t.Color = [0, 0, 0]
t.FontSize = 12
t.WindowLocation = "Upper Center"

cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
view.CameraPosition = [cx + 0.12 * (x1 - x0), cy, 1]
view.CameraFocalPoint = [cx + 0.12 * (x1 - x0), cy, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.55 * (y1 - y0)
SaveScreenshot(out, view, ImageResolution=[WIDTH_PX, height_px])
print(f"wrote {out} ({WIDTH_PX} x {height_px} px, {stem}, force cap {cap:.4g} N)")
