"""ParaView batch script: the time series of a main-job run to failure (fracture.pvd) as
spheres scaled by radius, coloured by the xx component of the Zhou stress tensor, with the
broken bonds drawn as thick red lines, at the last snapshot; writes a PNG.

usage: pvbatch scripts/paraview_fracture.py OUT/fracture.pvd picture.png [component]

component: XX (default), YY, ZZ, XY, YZ, XZ or Magnitude. Before drawing, the script
checks what the pipeline sees: the series has at least two times, the Zhou tensor has 9
components, the glyphs cover every particle and the last snapshot has broken bonds;
a failed check exits with status 1. Written for ParaView 5.10 and 5.11 (paraview.simple),
the steps of docs/outputs.md, "In ParaView".
"""
import sys

from paraview import servermanager
from paraview.simple import (PVDReader, Glyph, Threshold, Show, Hide, ColorBy, CreateRenderView, ResetCamera,
                             SaveScreenshot, UpdatePipeline)


def fail(message):
    print(f"paraview_fracture.py: {message}", file=sys.stderr)
    sys.exit(1)


def main():
    if len(sys.argv) < 3:
        fail("usage: pvbatch scripts/paraview_fracture.py OUT/fracture.pvd picture.png [component]")
    pvd, png = sys.argv[1], sys.argv[2]
    component = sys.argv[3] if len(sys.argv) > 3 else "XX"

    series = PVDReader(FileName=pvd)
    series.UpdatePipelineInformation()
    times = list(series.TimestepValues)
    if len(times) < 2:
        fail(f"{pvd}: {len(times)} time steps, expected a series")
    last = times[-1]
    UpdatePipeline(time=last, proxy=series)
    data = servermanager.Fetch(series)
    tensor = data.GetPointData().GetArray("zhou_stress")
    if tensor is None or tensor.GetNumberOfComponents() != 9:
        fail(f"{pvd}: no 9-component point array zhou_stress at t = {last}")
    n_points = data.GetNumberOfPoints()

    view = CreateRenderView()
    view.ViewSize = [900, 900]
    view.ViewTime = last
    view.OrientationAxesVisibility = 0

    # particles: a sphere glyph of diameter 1 scaled by 2 radius, one per particle
    spheres = Glyph(Input=series, GlyphType="Sphere")
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0
    spheres.GlyphMode = "All Points"
    UpdatePipeline(time=last, proxy=spheres)
    glyph_points = servermanager.Fetch(spheres).GetNumberOfPoints()
    if glyph_points < n_points:
        fail(f"the glyphs have {glyph_points} points for {n_points} particles")
    shown = Show(spheres, view)
    ColorBy(shown, ("POINTS", "zhou_stress", component))
    shown.RescaleTransferFunctionToDataRange(True, False)
    shown.SetScalarBarVisibility(view, True)

    # broken bonds: the line cells with broken = 1
    broken = Threshold(Input=series)
    broken.Scalars = ["CELLS", "broken"]
    if hasattr(broken, "LowerThreshold"):  # ParaView >= 5.10
        broken.LowerThreshold, broken.UpperThreshold = 1, 1
    else:
        broken.ThresholdRange = [1, 1]
    UpdatePipeline(time=last, proxy=broken)
    n_broken = servermanager.Fetch(broken).GetNumberOfCells()
    if n_broken == 0:
        fail(f"{pvd}: no broken bond at t = {last}")
    cracks = Show(broken, view)
    ColorBy(cracks, None)
    cracks.SetRepresentationType("Surface")
    cracks.LineWidth = 3.0
    cracks.AmbientColor = cracks.DiffuseColor = [0.9, 0.1, 0.1]
    Hide(series, view)

    ResetCamera(view)
    SaveScreenshot(png, view, ImageResolution=[900, 900])
    print(f"{png}: {n_points} particles, {n_broken} broken bonds at t = {last:.4g} s, coloured by zhou_stress {component}")


main()
