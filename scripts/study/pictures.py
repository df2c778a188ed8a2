#!/usr/bin/python3
"""ParaView-style pictures of the rolling-missile study, rendered headless with VTK.

    xvfb-run -a pictures.py STUDY REPORT

STUDY is out/PRESET of cases/rolling-missile (runs.json names the runs), REPORT the report
folder. Renders, from the run with volume snapshots (study.toml: snapshots = true):
  - surface_cp.png: the surface pressure coefficient at the run's last step;
  - mach_planes.png: the Mach number on cutting planes through the canards (x = 3 D, their
    hinge) and the tails (x = 19.25 D, their mid-chord), seen from upstream;
  - vortices.png: the canard vortices, an iso-surface of the Q criterion (Q = 0.05 (V/D)^2
    with the velocity in units of a_inf: the rotation rate exceeding the strain rate) between
    the canards and the base, over the grey body;
  - animation/frame_NNN.png (and animation.gif when Pillow is at hand): the surface C_p over
    the last revolution, one frame per snapshot, the camera fixed in the inertial frame.
Writes REPORT/pictures.json: the files and their captions. Uses python3-vtk9 (never pvpython:
Debian's python3-paraview conflicts with libvtk9-dev).
"""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

import vtk

CANARD_PLANE_X = 3.0
TAIL_PLANE_X = 19.25
Q_LEVEL = 0.05  # (V/D)^2 in a_inf units: V = 1.6 a_inf, D = 1


def series(pvd):
    """(time, file) of a .pvd collection, in order."""
    root = ElementTree.parse(pvd).getroot()
    folder = os.path.dirname(pvd)
    return [(float(d.get("timestep")), os.path.join(folder, d.get("file")))
            for d in root.iter("DataSet")]


def read(path):
    reader = vtk.vtkXMLUnstructuredGridReader() if path.endswith(".vtu") else vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def lookup_table(lo, hi):
    lut = vtk.vtkLookupTable()
    lut.SetTableRange(lo, hi)
    lut.SetHueRange(0.667, 0.0)  # blue to red, as ParaView's rainbow
    lut.Build()
    return lut


def colored_actor(data, array, lo, hi, cell_data=True):
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputData(data)
    if cell_data:
        mapper.SetScalarModeToUseCellFieldData()
    else:
        mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray(array)
    mapper.SetLookupTable(lookup_table(lo, hi))
    mapper.SetScalarRange(lo, hi)
    mapper.ScalarVisibilityOn()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    return actor, mapper


def scalar_bar(mapper, title):
    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(mapper.GetLookupTable())
    bar.SetTitle(title)
    bar.SetNumberOfLabels(5)
    bar.SetWidth(0.08)
    bar.SetHeight(0.5)
    bar.GetTitleTextProperty().SetColor(0, 0, 0)
    bar.GetLabelTextProperty().SetColor(0, 0, 0)
    return bar


def caption(text):
    """A line of text at the top left of its viewport."""
    t = vtk.vtkTextActor()
    t.SetInput(text)
    t.GetTextProperty().SetFontSize(18)
    t.GetTextProperty().SetColor(0, 0, 0)
    t.GetTextProperty().SetVerticalJustificationToTop()
    t.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
    t.GetPositionCoordinate().SetValue(0.01, 0.97)
    return t


def render(path, renderers, size=(1200, 700)):
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(*size)
    for r in renderers:
        window.AddRenderer(r)
    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    window.Finalize()
    return path


def renderer(viewport=(0, 0, 1, 1)):
    r = vtk.vtkRenderer()
    r.SetBackground(1, 1, 1)
    r.SetViewport(*viewport)
    return r


def oblique_camera(r, focus=(10.0, 0.0, 0.0), distance=16.0):
    camera = r.GetActiveCamera()
    camera.SetFocalPoint(*focus)
    camera.SetPosition(focus[0] - 0.75 * distance, -0.55 * distance, 0.5 * distance)
    camera.SetViewUp(0, 0, 1)


def surface_cp(surface, path, label):
    r = renderer()
    actor, mapper = colored_actor(surface, "cp", -0.3, 1.0)
    r.AddActor(actor)
    r.AddActor2D(scalar_bar(mapper, "Cp"))
    r.AddActor2D(caption(label))
    oblique_camera(r)
    return render(path, [r])


def plane_slice(volume, x):
    plane = vtk.vtkPlane()
    plane.SetOrigin(x, 0, 0)
    plane.SetNormal(1, 0, 0)
    cut = vtk.vtkCutter()
    cut.SetCutFunction(plane)
    cut.SetInputData(volume)
    cut.Update()
    return cut.GetOutput()


def mach_planes(volume, path, label):
    views = []
    for k, (x, name) in enumerate(((CANARD_PLANE_X, "canards"), (TAIL_PLANE_X, "tails"))):
        r = renderer((0.5 * k, 0.0, 0.5 * (k + 1), 1.0))
        actor, mapper = colored_actor(plane_slice(volume, x), "mach", 1.0, 2.0)
        r.AddActor(actor)
        if k == 1:
            r.AddActor2D(scalar_bar(mapper, "Mach"))
        r.AddActor2D(caption(f"x = {x:g} D ({name}); {label}" if k == 0 else f"x = {x:g} D ({name})"))
        camera = r.GetActiveCamera()
        camera.SetFocalPoint(x, 0, 0)
        camera.SetPosition(x - 10.0, 0, 0)  # from upstream, looking aft
        camera.SetViewUp(0, 0, 1)
        camera.SetParallelProjection(1)
        camera.SetParallelScale(2.5)
        views.append(r)
    return render(path, views, size=(1400, 650))


def q_criterion(volume):
    """The volume's velocity (cell data) to points, its gradient and Q criterion."""
    to_points = vtk.vtkCellDataToPointData()
    to_points.SetInputData(volume)
    to_points.Update()
    gradient = vtk.vtkGradientFilter()
    gradient.SetInputConnection(to_points.GetOutputPort())
    gradient.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "velocity")
    gradient.SetComputeQCriterion(1)
    gradient.SetQCriterionArrayName("q")
    gradient.SetComputeGradient(0)
    gradient.Update()
    return gradient.GetOutput()


def vortices(volume, surface, path, label):
    with_q = q_criterion(volume)
    box = vtk.vtkBox()
    box.SetBounds(CANARD_PLANE_X, 20.5, -2.5, 2.5, -2.5, 2.5)
    clip = vtk.vtkExtractGeometry()
    clip.SetInputData(with_q)
    clip.SetImplicitFunction(box)
    clip.Update()
    contour = vtk.vtkContourFilter()
    contour.SetInputConnection(clip.GetOutputPort())
    contour.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "q")
    contour.SetValue(0, Q_LEVEL)
    contour.Update()
    iso = contour.GetOutput()
    r = renderer()
    body = vtk.vtkDataSetMapper()
    body.SetInputData(surface)
    body.ScalarVisibilityOff()
    body_actor = vtk.vtkActor()
    body_actor.SetMapper(body)
    body_actor.GetProperty().SetColor(0.75, 0.75, 0.75)
    r.AddActor(body_actor)
    elevation = vtk.vtkElevationFilter()  # colour the iso-surface by x: from canards to base
    elevation.SetInputData(iso)
    elevation.SetLowPoint(CANARD_PLANE_X, 0, 0)
    elevation.SetHighPoint(20.0, 0, 0)
    elevation.Update()
    mapper = vtk.vtkDataSetMapper()
    mapper.SetInputConnection(elevation.GetOutputPort())
    mapper.SetScalarRange(0, 1)
    mapper.SetLookupTable(lookup_table(0, 1))
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    r.AddActor(actor)
    r.AddActor2D(caption(f"Q = {Q_LEVEL:g} (V/D)^2 iso-surface, coloured by x; {label}"))
    oblique_camera(r)
    render(path, [r])
    return path, iso.GetNumberOfCells()


def animation(frames, folder, label):
    os.makedirs(folder, exist_ok=True)
    written = []
    for k, (time, f) in enumerate(frames):
        r = renderer()
        actor, mapper = colored_actor(read(f), "cp", -0.3, 1.0)
        r.AddActor(actor)
        r.AddActor2D(scalar_bar(mapper, "Cp"))
        r.AddActor2D(caption(f"{label}: t = {time * 1000:.2f} ms"))
        oblique_camera(r)
        written.append(render(os.path.join(folder, f"frame_{k:03d}.png"), [r], size=(800, 480)))
    gif = None
    try:
        from PIL import Image

        images = [Image.open(p).convert("P", palette=Image.ADAPTIVE) for p in written]
        gif = os.path.join(os.path.dirname(folder), "animation.gif")
        images[0].save(gif, save_all=True, append_images=images[1:], duration=120, loop=0)
    except ImportError:
        pass
    return written, gif


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    study, report = argv[1:]
    with open(os.path.join(study, "runs.json")) as f:
        runs = json.load(f)["runs"]
    chosen = [r for r in runs if r.get("snapshots")]
    if not chosen:
        print("pictures.py: error: no run with snapshots = true in runs.json", file=sys.stderr)
        return 1
    run = chosen[0]
    solve = os.path.join(study, run["name"], "out", "solve")
    volumes = series(os.path.join(solve, "solution.pvd"))
    surfaces = series(os.path.join(solve, "surface.pvd"))
    if not volumes or not surfaces:
        print(f"pictures.py: error: no snapshots in {solve}", file=sys.stderr)
        return 1
    os.makedirs(report, exist_ok=True)
    label = f"{run['title']}, t = {volumes[-1][0] * 1000:.1f} ms"
    volume, surface = read(volumes[-1][1]), read(surfaces[-1][1])
    pictures = []
    pictures.append({"file": os.path.basename(surface_cp(surface, os.path.join(report, "surface_cp.png"), label)),
                     "caption": f"Surface pressure coefficient, {label}."})
    pictures.append({"file": os.path.basename(mach_planes(volume, os.path.join(report, "mach_planes.png"), label)),
                     "caption": f"Mach number on cutting planes through the canards (x = {CANARD_PLANE_X:g} D) and the tails (x = {TAIL_PLANE_X:g} D), seen from upstream; {label}."})
    path, cells = vortices(volume, surface, os.path.join(report, "vortices.png"), label)
    pictures.append({"file": os.path.basename(path),
                     "caption": f"Canard vortices: Q-criterion iso-surface (Q = {Q_LEVEL:g} (V/D)^2, {cells} facets), coloured from the canards (blue) to the base (red); {label}."})
    period_s = run["period_revolutions"] / run["frequency_hz"]
    last_time = surfaces[-1][0]
    frames = [s for s in surfaces if s[0] > last_time - period_s + 1e-9]
    written, gif = animation(frames, os.path.join(report, "animation"), run["title"])
    pictures.append({"file": "animation/frame_000.png", "frames": [os.path.relpath(p, report) for p in written],
                     "gif": os.path.basename(gif) if gif else None,
                     "caption": f"Animation of the last revolution, {len(written)} frames: surface C_p, {run['title']}."})
    with open(os.path.join(report, "pictures.json"), "w") as f:
        json.dump({"run": run["name"], "pictures": pictures}, f, indent=1)
    print(f"pictures: {len(pictures)} pictures and {len(written)} animation frames in {report}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
