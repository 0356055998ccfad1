#!/usr/bin/env python3
"""Open an abrade run in ParaView: elements as spheres, beams as lines, the
workpiece plane.

In ParaView:   pvpython viz/scripts/paraview_view.py RESULTS_DIR [--screenshot F.png]
          or   paraview --script=viz/scripts/paraview_view.py  (RESULTS_DIR from
               the ABRADE_RESULTS environment variable)
Without ParaView, /usr/bin/python3 viz/scripts/paraview_view.py RESULTS_DIR --check
reads the run's VTK files with VTK's own Python module and prints the view it
would build (what is coloured by what), so the plan can be tested anywhere.

The view: elements (vtk/elements.pvd) as sphere glyphs of their radius, coloured
by temperature when the run computed it, else by speed; third-body elements
picked out by the `third_body` array; beams (vtk/beams.pvd) as lines coloured by
`broken` (intact 0, broken 1), broken ones drawn on top; the workpiece plane z = 0
under the body; the time of the collection drives the animation.
"""
import argparse
import os
import re
import sys


def read_collection(pvd):
    """(time, file) of every step of a .pvd collection."""
    with open(pvd) as f:
        text = f.read()
    steps = re.findall(r'timestep="([^"]+)"[^>]*file="([^"]+)"', text)
    return [(float(t), os.path.join(os.path.dirname(pvd), name)) for t, name in steps]


def plan(results):
    """The view as data: which files, which arrays colour what, the plane's extent."""
    vtk_dir = os.path.join(results, "vtk")
    elements = os.path.join(vtk_dir, "elements.pvd")
    beams = os.path.join(vtk_dir, "beams.pvd")
    for p in (elements, beams):
        if not os.path.exists(p):
            sys.exit(f"{p}: not found (was the run made with output.vtk = true?)")
    steps = read_collection(elements)
    if not steps:
        sys.exit(f"{elements}: no steps")
    return {"elements": elements, "beams": beams, "steps": steps}


def arrays_of_last_step(p):
    """Point arrays of the elements and cell arrays of the beams, read with VTK."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    def read(path):
        r = vtkXMLPolyDataReader()
        r.SetFileName(path)
        r.Update()
        return r.GetOutput()

    el = read(p["steps"][-1][1])
    beam_steps = read_collection(p["beams"])
    bm = read(beam_steps[-1][1])
    pd, cd = el.GetPointData(), bm.GetCellData()
    points = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    cells = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
    bounds = el.GetBounds()
    return points, cells, bounds, el.GetNumberOfPoints(), bm.GetNumberOfCells()


def colouring(points, cells):
    element = next((a for a in points if a.startswith("temperature")), None)
    element = element or next((a for a in points if a.startswith("velocity")), None)
    beam = "broken" if "broken" in cells else None
    return element, beam


def check(results):
    p = plan(results)
    points, cells, bounds, n_el, n_beams = arrays_of_last_step(p)
    element, beam = colouring(points, cells)
    if "radius [m]" not in points:
        sys.exit("elements carry no 'radius [m]' array")
    print(f"steps: {len(p['steps'])}, t = {p['steps'][0][0]:.6g} .. {p['steps'][-1][0]:.6g} s")
    print(f"elements: {n_el} spheres scaled by 'radius [m]', coloured by {element!r}")
    print(f"third body: {'third_body' in points}")
    print(f"beams: {n_beams} lines, coloured by {beam!r}")
    print(f"workpiece plane z = 0 over x {bounds[0]:.3g} .. {bounds[1]:.3g} m, "
          f"y {bounds[2]:.3g} .. {bounds[3]:.3g} m")
    print("element arrays: " + ", ".join(points))
    print("beam arrays: " + ", ".join(cells))


def paraview_view(results, screenshot=None):
    import paraview.simple as pv  # only inside ParaView

    p = plan(results)
    elements = pv.PVDReader(registrationName="elements", FileName=p["elements"])
    beams = pv.PVDReader(registrationName="beams", FileName=p["beams"])
    elements.UpdatePipeline()
    points = list(elements.PointData.keys())
    cells = list(beams.CellData.keys()) if beams.CellData else []
    element_array, beam_array = colouring(points, cells)
    view = pv.GetActiveViewOrCreate("RenderView")

    spheres = pv.Glyph(registrationName="spheres", Input=elements, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius [m]"]
    spheres.ScaleFactor = 2.0  # the unit sphere glyph has diameter 1
    spheres.GlyphMode = "All Points"
    shown = pv.Show(spheres, view)
    if element_array:
        pv.ColorBy(shown, ("POINTS", element_array, "Magnitude"))
        shown.SetScalarBarVisibility(view, True)

    if "third_body" in points:
        third = pv.Threshold(registrationName="third body", Input=spheres, Scalars=["POINTS", "third_body"])
        third.LowerThreshold, third.UpperThreshold = 0.5, 1.5
        shown_third = pv.Show(third, view)
        shown_third.AmbientColor = shown_third.DiffuseColor = [1.0, 0.0, 1.0]

    lines = pv.Show(beams, view)
    lines.SetRepresentationType("Wireframe")
    if beam_array:
        pv.ColorBy(lines, ("CELLS", beam_array))
        lut = pv.GetColorTransferFunction(beam_array)
        lut.ApplyPreset("Cool to Warm", True)
        lut.RescaleTransferFunction(0.0, 1.0)

    b = elements.GetDataInformation().GetBounds()
    size = max(b[1] - b[0], b[3] - b[2])
    plane = pv.Plane(registrationName="workpiece z = 0")
    plane.Origin = [b[0] - size, b[2] - size, 0.0]
    plane.Point1 = [b[1] + size, b[2] - size, 0.0]
    plane.Point2 = [b[0] - size, b[3] + size, 0.0]
    shown_plane = pv.Show(plane, view)
    shown_plane.DiffuseColor = [0.6, 0.6, 0.65]
    shown_plane.Opacity = 0.6

    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = p["steps"][-1][0]
    if element_array:  # the colour range of the last step, not of t = 0
        shown.RescaleTransferFunctionToDataRange(False, True)
    view.CameraPosition = [0.5 * (b[0] + b[1]), b[2] - 4 * size, 0.8 * size]
    view.CameraFocalPoint = [0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.3 * size]
    view.CameraViewUp = [0, 0, 1]
    pv.Render(view)
    if screenshot:
        pv.SaveScreenshot(screenshot, view, ImageResolution=[1200, 900])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", default=os.environ.get("ABRADE_RESULTS"))
    ap.add_argument("--check", action="store_true", help="print the plan with VTK, no ParaView")
    ap.add_argument("--screenshot", help="save a PNG of the view (ParaView only)")
    a = ap.parse_args()
    if not a.results:
        sys.exit("give the results directory (or set ABRADE_RESULTS)")
    if a.check:
        check(a.results)
    else:
        paraview_view(a.results, a.screenshot)


if __name__ == "__main__":
    main()
