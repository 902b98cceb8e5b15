"""ParaView batch script: the time series of a main-job run to failure (fracture.pvd) as
spheres scaled by radius, coloured by one component of the Zhou stress tensor on a
diverging map centred on 0, with the broken bonds drawn as black tubes over them, at the last
snapshot; writes a PNG.

usage: xvfb-run -a -s "-noreset -screen 0 1280x1024x24" \
           pvbatch scripts/paraview_fracture.py OUT/fracture.pvd picture.png [component]

component: XX (default), YY, ZZ, XY, YZ, XZ or Magnitude. Debian's pvbatch needs an X
display, hence xvfb-run (package xvfb; tools/ensure-deps --paraview), whose server must
not reset when its first client leaves (-noreset; docs/outputs.md). Before drawing, the
script checks what the pipeline sees: the series has at least two times, the Zhou tensor
has 9 components, the glyphs cover every particle and the last snapshot has broken bonds;
after setting the colours it checks that the colour map reads that component (not the
magnitude) over the range of that component: symmetric about 0, to its 99th percentile
of |value|, so that the few particles at the platens do not wash the rest out. A failed
check exits with status 1. In 2D the bonds are lifted towards the camera by the largest
radius so that the spheres do not hide them; in 3D, where the crack runs inside the
tablet, the spheres are drawn translucent.
Written for ParaView 5.10 and 5.11 (paraview.simple), the steps of docs/outputs.md,
"In ParaView".
"""
import sys

import numpy as np
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy
from paraview.simple import (PVDReader, Glyph, Threshold, ExtractSurface, Transform, Tube, Show, Hide, ColorBy, CreateRenderView,
                             ResetCamera, GetColorTransferFunction, GetScalarBar, SaveScreenshot, UpdatePipeline)

# the 9 components of a tensor as the main job writes it (row-major; it is symmetric)
COMPONENTS = {"XX": 0, "XY": 1, "XZ": 2, "YX": 3, "YY": 4, "YZ": 5, "ZX": 6, "ZY": 7, "ZZ": 8}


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
    lut = GetColorTransferFunction("zhou_stress")
    lut.ApplyPreset("Cool to Warm", True)
    if component == "Magnitude":
        lut.VectorMode = "Magnitude"
        lo, hi = tensor.GetRange(-1)
    else:
        if component not in COMPONENTS:
            fail(f"component {component}: expected one of {', '.join(COMPONENTS)} or Magnitude")
        lut.VectorMode = "Component"
        lut.VectorComponent = COMPONENTS[component]
        v = vtk_to_numpy(tensor)[:, COMPONENTS[component]]
        m = float(np.percentile(np.abs(v), 99)) or 1.0  # the 1 % largest (at the platens) saturate
        lo, hi = -m, m  # centred on 0: tension red, compression blue
    lut.RescaleTransferFunction(lo, hi)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "zhou_stress", component
    shown.SetScalarBarVisibility(view, True)
    # what the picture shows: the component asked for over its range, not the magnitude
    if component != "Magnitude" and (lut.VectorMode != "Component" or lut.VectorComponent != COMPONENTS[component]):
        fail(f"the colour map reads {lut.VectorMode} {lut.VectorComponent}, not zhou_stress {component}")
    got = lut.RGBPoints[0], lut.RGBPoints[-4]
    if abs(got[0] - lo) > 1e-6 * (hi - lo) or abs(got[1] - hi) > 1e-6 * (hi - lo):
        fail(f"the colour map spans {got}, not the range of zhou_stress {component} [{lo:.4g}, {hi:.4g}]")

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
    # over the spheres: in 2D (every z = 0) the bonds lifted by the largest radius towards
    # the camera, which looks down -z; in 3D the spheres translucent
    z_lo, z_hi = data.GetBounds()[4:6]
    r_max = data.GetPointData().GetArray("radius").GetRange()[1]
    flat = z_hi - z_lo <= 1e-9 * max(r_max, 1e-300)
    lifted = Transform(Input=ExtractSurface(Input=broken))  # Tube takes polydata
    lifted.Transform = "Transform"
    lifted.Transform.Translate = [0.0, 0.0, 1.5 * r_max if flat else 0.0]
    tubes = Tube(Input=lifted)
    tubes.Radius = 0.12 * r_max
    tubes.NumberofSides = 12
    cracks = Show(tubes, view)
    cracks.ColorArrayName = ["POINTS", ""]  # a solid colour
    cracks.AmbientColor = cracks.DiffuseColor = [0.05, 0.05, 0.05]  # black: red is tension
    if not flat:
        shown.Opacity = 0.3
    Hide(series, view)

    view.CameraPosition = [0.0, 0.0, 1.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    ResetCamera(view)
    SaveScreenshot(png, view, ImageResolution=[900, 900])
    print(f"{png}: {n_points} particles, {n_broken} broken bonds at t = {last:.4g} s, coloured by zhou_stress {component} "
          f"over [{lo:.4g}, {hi:.4g}]")


main()
