#!/usr/bin/python3
"""ParaView rendering of the von Mises stress of a nanoindentation run, seen along -z.

Run with ParaView 5.11 (Debian 12 python3-paraview, headless under Xvfb) on 2026-12-13 for all
three cuts: docs/figures/paraview_von_mises_*.png, commands in docs/user-guide.md ("ParaView").
python3-paraview conflicts with the build's python3-vtk9/libvtk9-dev: install it on a machine
without the build dependencies, or swap the packages and back (`bash .ci/deps.sh`). Debian's
ParaView renders through X: on a headless machine run it as `xvfb-run -a pvbatch ...`.

usage: pvbatch viz/paraview_von_mises.py RUN_DIR OUT.png [--time T] [--cut slab|clip|none]
           [--slab 2.0] [--vmax GPa] [--representation gaussian|points] [--size 1600 1000]

Opens RUN_DIR/particles.pvd, takes the last time step (or the one nearest --time T, in ps) and
shows the particles (MD atoms and SPH particles alike) coloured by von_mises (GPa), with a colour
bar "von Mises stress (GPa)". The cut, at z0 = middle of the z range of the first time step:
  slab  (default) only the particles with |z - z0| < --slab Å (Calculator coordsZ + Threshold),
        the same section as viz/plot_von_mises_map.py;
  clip  a Clip by the plane z = z0 (whole vertex cells kept, the half z < z0), so the camera sees
        the cut face with the bulk behind it;
  none  all particles (the camera then sees the z = max face).
The camera looks along -z (parallel projection, y up) and frames the particles. The colour scale
runs from 0 to --vmax, by default the 99th percentile of von_mises of what is shown. Writes
OUT.png. Runs under pvbatch or pvpython, or /usr/bin/python3 where python3-paraview is installed.
"""
import argparse
import os
import sys

from paraview.simple import *  # noqa: F401,F403  (pvbatch / pvpython only)


def setp(proxy, name, value):
    """Set a proxy property if this ParaView has it; return whether it was set."""
    try:
        setattr(proxy, name, value)
        return True
    except (AttributeError, ValueError, TypeError):
        return False


def nearest(values, t):
    return min(range(len(values)), key=lambda i: abs(values[i] - t))


def percentile_of(source, array, q, t):
    """q-th percentile of a point array of `source` at time t (None if it cannot be fetched)."""
    try:
        import numpy as np
        from paraview import servermanager
        try:
            from vtkmodules.util.numpy_support import vtk_to_numpy
        except ImportError:
            from vtk.util.numpy_support import vtk_to_numpy
        source.UpdatePipeline(t)
        data = servermanager.Fetch(source)
        if data is not None and data.IsA("vtkMultiBlockDataSet") and data.GetNumberOfBlocks() > 0:
            data = data.GetBlock(0)
        arr = data.GetPointData().GetArray(array) if data is not None else None
        if arr is None or arr.GetNumberOfTuples() == 0:
            return None
        return float(np.percentile(vtk_to_numpy(arr), q))
    except Exception:  # noqa: BLE001  (no numpy, or Fetch unavailable: fall back to the range)
        return None


def main():
    ap = argparse.ArgumentParser(description="ParaView von Mises rendering (pvbatch)")
    ap.add_argument("run", help="run output folder with particles.pvd")
    ap.add_argument("png", help="output image")
    ap.add_argument("--time", type=float, help="time in ps (nearest step; default: the last)")
    ap.add_argument("--cut", choices=["slab", "clip", "none"], default="slab")
    ap.add_argument("--slab", type=float, default=2.0, help="half thickness of the slab (Å)")
    ap.add_argument("--vmax", type=float, help="top of the colour scale (GPa)")
    ap.add_argument("--representation", choices=["gaussian", "points"], default="gaussian")
    ap.add_argument("--size", type=int, nargs=2, default=[1600, 1000], metavar=("W", "H"))
    a = ap.parse_args()

    pvd = os.path.join(a.run, "particles.pvd")
    if not os.path.exists(pvd):
        print(f"no {pvd}", file=sys.stderr)
        return 1
    reader = PVDReader(FileName=pvd)
    reader.UpdatePipelineInformation()
    tv = reader.TimestepValues  # a list, or a bare number when the series has one step
    try:
        times = [float(x) for x in tv]
    except TypeError:
        times = [float(tv)] if tv is not None else []
    times = times or [0.0]
    t = times[-1] if a.time is None else times[nearest(times, a.time)]

    # z0 from the first (undeformed) step, as in plot_von_mises_map.py.
    reader.UpdatePipeline(times[0])
    b0 = reader.GetDataInformation().GetBounds()
    z0 = 0.5 * (b0[4] + b0[5])

    shown = reader
    if a.cut == "slab":
        calc = Calculator(Input=reader)
        setp(calc, "AttributeType", "Point Data")
        calc.ResultArrayName = "zcoord"
        calc.Function = "coordsZ"
        thr = Threshold(Input=calc)
        thr.Scalars = ["POINTS", "zcoord"]
        lo, hi = z0 - a.slab, z0 + a.slab
        if not (setp(thr, "LowerThreshold", lo) and setp(thr, "UpperThreshold", hi)):
            thr.ThresholdRange = [lo, hi]  # ParaView < 5.10
        setp(thr, "ThresholdMethod", "Between")
        shown = thr
    elif a.cut == "clip":
        clip = Clip(Input=reader)
        clip.ClipType = "Plane"
        clip.ClipType.Origin = [0.5 * (b0[0] + b0[1]), 0.5 * (b0[2] + b0[3]), z0]
        clip.ClipType.Normal = [0.0, 0.0, 1.0]
        setp(clip, "Invert", 1)       # keep z < z0 (the side the normal points away from)
        setp(clip, "Crinkleclip", 1)  # keep whole (vertex) cells, do not cut them
        shown = clip

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(a.size)
    setp(view, "UseColorPaletteForBackground", 0)
    view.Background = [1.0, 1.0, 1.0]
    setp(view, "OrientationAxesVisibility", 0)
    setp(view, "ViewTime", t)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    shown.UpdatePipeline(t)

    disp = Show(shown, view)
    if a.representation == "gaussian":
        disp.SetRepresentationType("Point Gaussian")
        setp(disp, "ShaderPreset", "Sphere")
        setp(disp, "GaussianRadius", 0.9)  # Å, a bit under half the 2.03 Å (010) layer spacing
        setp(disp, "ScaleByArray", 0)
    else:
        disp.SetRepresentationType("Points")
        setp(disp, "PointSize", 6.0)
        setp(disp, "RenderPointsAsSpheres", 1)
    ColorBy(disp, ("POINTS", "von_mises"))
    lut = GetColorTransferFunction("von_mises")
    try:
        lut.ApplyPreset("Viridis (matplotlib)", True)
    except Exception:  # noqa: BLE001  (preset names differ between versions; keep the default)
        pass
    vmax = a.vmax
    if vmax is None:
        vmax = percentile_of(shown, "von_mises", 99.0, t)
    if vmax is None or not vmax > 0:
        rng = shown.PointData["von_mises"].GetRange()
        vmax = rng[1] if rng[1] > 0 else 1.0
    lut.RescaleTransferFunction(0.0, vmax)
    setp(lut, "AutomaticRescaleRangeMode", "Never")
    disp.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "von Mises stress (GPa)"
    setp(bar, "ComponentTitle", "")
    setp(bar, "TitleColor", [0.0, 0.0, 0.0])
    setp(bar, "LabelColor", [0.0, 0.0, 0.0])

    label = Text(Text=f"t = {t:g} ps   von Mises stress, "
                      + {"slab": f"section {z0 - a.slab:.2f} < z < {z0 + a.slab:.2f} A",
                         "clip": f"clipped at z = {z0:.2f} A",
                         "none": "all particles"}[a.cut]
                      + "   (MD atoms on top, SPH particles below)")
    tdisp = Show(label, view)
    setp(tdisp, "Color", [0.0, 0.0, 0.0])
    setp(tdisp, "FontSize", 14)
    if not setp(tdisp, "WindowLocation", "Upper Center"):
        setp(tdisp, "WindowLocation", "UpperCenter")  # ParaView < 5.11 spelling

    # Camera along -z: from +z towards z0, y up, parallel projection framing the particles.
    b = shown.GetDataInformation().GetBounds()
    cx, cy = 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3])
    wx, wy = max(b[1] - b[0], 1.0), max(b[3] - b[2], 1.0)
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = [cx, cy, z0]
    view.CameraPosition = [cx, cy, b[5] + 4.0 * max(wx, wy)]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    aspect = a.size[0] / float(a.size[1])
    view.CameraParallelScale = 0.55 * max(wy, wx / aspect)
    Render(view)
    try:
        SaveScreenshot(a.png, view, ImageResolution=list(a.size))
    except TypeError:  # very old ParaView
        WriteImage(a.png, view)
    print(f"t = {t:g} ps, z0 = {z0:.3f} A, cut {a.cut}, colour scale 0 .. {vmax:.3f} GPa; wrote {a.png}")
    return 0


if __name__ == "__main__":
    # Leave without the interpreter's teardown: under Xvfb, Debian's ParaView 5.11 fails a GLX
    # MakeCurrent while destroying the render window after the image is written (exit 1).
    rc = main()
    sys.stdout.flush()
    os._exit(rc)
