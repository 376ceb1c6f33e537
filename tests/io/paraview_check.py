#!/usr/bin/env pvpython
"""Opens SoftImpact result folders with ParaView itself and checks what it reads.

Usage: pvpython paraview_check.py [--images DIR] [--docs-image FILE.png] RUN_DIR [RUN_DIR ...]

For every folder (docs/results.md): results.pvd and every frame it lists are opened with
ParaView's readers (PVDReader, XMLUnstructuredGridReader, XMLImageDataReader); the readers must
print no error or warning; every documented array must be there with its component count and
type, sane values and its unit in `si_units`; the reader's time steps must equal the .pvd's;
each frame's `TimeValue` must equal its time step; the shell damage arrays must sit on the
shell block only. For a coupled run it renders the damage fringe and the gelatin volume fraction
with SaveScreenshot and checks that each image is not blank. Exit status 0 when everything
passes, 1 otherwise (each failure is printed as `FAIL ...`).

Run it through scripts/paraview-check.sh, which finds or unpacks ParaView and starts Xvfb.
"""
import argparse
import json
import os
import re
import sys
import tempfile
import tomllib
import xml.etree.ElementTree as ET

failures = []
facts = []
ANSI = re.compile(r"\x1b\[[0-9;]*m")  # vtkLogger colours its lines


def fail(msg):
    failures.append(msg)
    print("FAIL " + msg, flush=True)


def check(cond, msg):
    if not cond:
        fail(msg)
    return cond


def fact(msg):
    facts.append(msg)
    print("  " + msg, flush=True)


class StderrCapture:
    """ParaView's readers report problems through vtkLogger on file descriptor 2 (not through
    Python), so the descriptor itself is redirected to a file and read back."""

    def __init__(self, where):
        self.file = tempfile.TemporaryFile(mode="w+b")
        self.saved = None
        self.where = where
        self.count = 0

    def __enter__(self):
        sys.stderr.flush()
        self.saved = os.dup(2)
        os.dup2(self.file.fileno(), 2)
        return self

    def __exit__(self, *exc):
        sys.stderr.flush()
        os.dup2(self.saved, 2)
        os.close(self.saved)
        self.file.seek(0)
        self.text = self.file.read().decode("utf-8", "replace")
        # Reported here so that messages before an exception are not lost.
        for p in self.problems():
            fail(f"{self.where}: ParaView reported: {ANSI.sub('', p).strip()}")
            self.count += 1
        return False

    def problems(self):
        pat = re.compile(r"(\bERR\||\bWARN\||\bERROR\b|\bWarning\b|Segmentation|Traceback)")
        return [l for l in self.text.splitlines() if pat.search(l)]


def pvd_entries(run_dir):
    root = ET.parse(os.path.join(run_dir, "results.pvd")).getroot()
    check(root.get("type") == "Collection", "results.pvd is not a VTKFile Collection")
    out = []
    for ds in root.iter("DataSet"):
        out.append(
            {
                "text": ds.get("timestep"),
                "t": float(ds.get("timestep")),
                "part": int(ds.get("part")),
                "name": ds.get("name"),
                "file": ds.get("file"),
            }
        )
    return out


# --- array checks on data sets fetched from ParaView -------------------------------------------

SHELL_POINT = {"displacement": (3, "m"), "velocity": (3, "m/s")}
SHELL_CELL_FIXED = {
    "damage_mean": (1, "1"),
    "failed_layers": (1, "1"),
    "eroded": (1, "1"),
}
RESULTANT_UNITS = {
    "N_xx": "N/m", "N_yy": "N/m", "N_xy": "N/m",
    "M_xx": "N", "M_yy": "N", "M_xy": "N",
    "Q_x": "N/m", "Q_y": "N/m",
}
HIDDENCELL = 32
VTK_QUAD = 9


def units_of(ds):
    a = ds.GetFieldData().GetAbstractArray("si_units")
    if a is None:
        return None
    vals = [a.GetValue(i) for i in range(a.GetNumberOfValues())]
    names = vals[0::2]
    return dict(zip(names, vals[1::2])), names


def arr(attrs, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    a = attrs.GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def check_time(ds, t, where):
    fd = ds.GetFieldData()
    tv = fd.GetArray("TimeValue")
    if check(tv is not None and tv.GetNumberOfTuples() == 1, f"{where}: no TimeValue field"):
        check(tv.GetValue(0) == t, f"{where}: TimeValue {tv.GetValue(0)!r} != time step {t!r}")
    cy = fd.GetArray("cycle")
    check(cy is not None and cy.GetNumberOfTuples() == 1, f"{where}: no cycle field")
    return int(cy.GetValue(0)) if cy is not None else -1


def check_units(ds, where):
    u = units_of(ds)
    if not check(u is not None, f"{where}: no si_units field array"):
        return {}
    units, names = u
    dup = sorted({n for n in names if names.count(n) > 1})
    check(not dup, f"{where}: si_units lists {dup} more than once")
    for attrs in (ds.GetPointData(), ds.GetCellData()):
        for i in range(attrs.GetNumberOfArrays()):
            n = attrs.GetArrayName(i)
            if n != "vtkGhostType":
                check(n in units, f"{where}: array {n} has no unit in si_units")
    return units


def check_shell(ds, ctx, where, t, initial_points=None):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    check(ds.IsA("vtkUnstructuredGrid"), f"{where}: shell is a {ds.GetClassName()}")
    ne, nn = ds.GetNumberOfCells(), ds.GetNumberOfPoints()
    check(ne == ctx["elements"], f"{where}: {ne} cells, summary.json says {ctx['elements']}")
    types = {ds.GetCellType(i) for i in range(ne)}
    check(types == {VTK_QUAD}, f"{where}: cell types {types}, expected only VTK_QUAD (9)")
    cycle = check_time(ds, t, where)
    units = check_units(ds, where)
    pd, cd = ds.GetPointData(), ds.GetCellData()
    for name, (nc, unit) in SHELL_POINT.items():
        a = pd.GetArray(name)
        if not check(a is not None, f"{where}: point array {name} missing"):
            continue
        nca = a.GetNumberOfComponents()
        check(nca == nc, f"{where}: {name} has {nca} components")
        check(a.GetNumberOfTuples() == nn, f"{where}: {name} has {a.GetNumberOfTuples()} tuples")
        check(units.get(name) == unit, f"{where}: unit of {name} {units.get(name)!r} != {unit!r}")
        v = vtk_to_numpy(a)
        check(np.all(np.isfinite(v)), f"{where}: {name} not finite")
    v = arr(pd, "velocity")
    if v is not None:
        vmax = float(np.max(np.linalg.norm(v, axis=1)))
        check(vmax <= 5 * ctx["v0"], f"{where}: |velocity| max {vmax} > 5 V0")
    pts = vtk_to_numpy(ds.GetPoints().GetData())
    d = arr(pd, "displacement")
    if d is not None and initial_points is not None:
        # x(t) - displacement(t) must be the initial mesh: proves point order and values intact.
        err = float(np.max(np.abs(pts - d - initial_points)))
        check(err < 1e-9, f"{where}: points - displacement differs from frame 0 by {err}")
        dmax = float(np.max(np.linalg.norm(d, axis=1)))
        check(dmax < ctx["side"], f"{where}: |displacement| max {dmax} >= plate side")

    damage = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
    damage = [n for n in damage if n.startswith("damage_")]
    check("damage_mean" in damage, f"{where}: damage_mean missing")
    for name in damage:
        a = cd.GetArray(name)
        nca = a.GetNumberOfComponents()
        check(nca == 1, f"{where}: {name} has {nca} components")
        check(units.get(name) == "1", f"{where}: unit of {name} {units.get(name)!r}")
        w = vtk_to_numpy(a)
        check(w.shape[0] == ne, f"{where}: {name} has {w.shape[0]} tuples")
        check(np.all(np.isfinite(w)) and w.min() >= 0 and w.max() <= 1,
              f"{where}: {name} outside 0..1 ({w.min()}..{w.max()})")
    modes = [m for m in ("damage_a", "damage_b", "damage_s") if m in damage]
    if len(modes) == 3:
        # The shell module's definition (shell_solver.cpp fill_frame): mean of the three modes.
        mean = (arr(cd, "damage_a") + arr(cd, "damage_b") + arr(cd, "damage_s")) / 3
        err = float(np.max(np.abs(mean - arr(cd, "damage_mean"))))
        check(err < 1e-12, f"{where}: damage_mean != mean of damage_a/b/s (max diff {err})")
    layers = ctx["layers"]
    per_layer = [n for n in damage if re.fullmatch(r"damage_[abs]_ip\d+", n)]
    check(len(per_layer) in (0, 3 * layers),
          f"{where}: {len(per_layer)} per-layer damage arrays, expected 3 x {layers}")

    for name, (nc, unit) in SHELL_CELL_FIXED.items():
        a = cd.GetArray(name)
        if check(a is not None, f"{where}: cell array {name} missing"):
            check(a.GetNumberOfComponents() == nc, f"{where}: {name} comps")
            check(units.get(name) == unit, f"{where}: unit of {name} {units.get(name)!r}")
    fl = arr(cd, "failed_layers")
    if fl is not None:
        check(np.all(fl == np.round(fl)) and fl.min() >= 0 and fl.max() <= layers,
              f"{where}: failed_layers not an integer in 0..{layers}")
    er_a, gh_a = cd.GetArray("eroded"), cd.GetArray("vtkGhostType")
    n_eroded = 0
    if check(er_a is not None and gh_a is not None, f"{where}: eroded / vtkGhostType missing"):
        check(er_a.GetDataTypeAsString() == "unsigned char",
              f"{where}: eroded is {er_a.GetDataTypeAsString()}, not unsigned char")
        check(gh_a.GetDataTypeAsString() == "unsigned char",
              f"{where}: vtkGhostType is {gh_a.GetDataTypeAsString()}")
        er, gh = vtk_to_numpy(er_a), vtk_to_numpy(gh_a)
        check(set(np.unique(er)) <= {0, 1}, f"{where}: eroded values {np.unique(er)}")
        check(np.array_equal(gh, np.where(er == 1, HIDDENCELL, 0)),
              f"{where}: vtkGhostType is not HIDDENCELL exactly on eroded cells")
        n_eroded = int(er.sum())
    for name, unit in RESULTANT_UNITS.items():
        a = cd.GetArray(name)
        if check(a is not None, f"{where}: resultant {name} missing"):
            check(a.GetNumberOfComponents() == 1, f"{where}: {name} comps")
            check(units.get(name) == unit, f"{where}: unit of {name} {units.get(name)!r}")
            check(np.all(np.isfinite(vtk_to_numpy(a))), f"{where}: {name} not finite")
    return {"points": pts - d if d is not None else None, "eroded": n_eroded, "cycle": cycle,
            "damage_max": float(arr(cd, "damage_mean").max()) if "damage_mean" in damage else 0,
            "arrays": (pd.GetNumberOfArrays(), cd.GetNumberOfArrays())}


def check_grid(ds, ctx, where, t):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    if not check(ds.IsA("vtkImageData"), f"{where}: euler is a {ds.GetClassName()}"):
        return {}
    dims = ds.GetDimensions()
    check(tuple(d - 1 for d in dims) == ctx["cells"],
          f"{where}: {dims} points per axis, summary.json says {ctx['cells']} cells")
    h = ctx["cell_size"]
    check(all(abs(s - h) < 1e-12 * h for s in ds.GetSpacing()),
          f"{where}: spacing {ds.GetSpacing()} != cell size {h}")
    nc, npnt = ds.GetNumberOfCells(), ds.GetNumberOfPoints()
    cycle = check_time(ds, t, where)
    units = check_units(ds, where)
    cd, pd = ds.GetCellData(), ds.GetPointData()
    names = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
    check(not [n for n in names if n.startswith("damage")], f"{where}: damage arrays on the grid")
    vf = [n for n in names if n.startswith("vf_")]
    check("vf_void" in vf and len(vf) >= 2, f"{where}: vf arrays {vf}")
    total = np.zeros(nc)
    for n in vf:
        a = cd.GetArray(n)
        check(a.GetNumberOfComponents() == 1 and a.GetNumberOfTuples() == nc, f"{where}: {n} shape")
        check(units.get(n) == "1", f"{where}: unit of {n} {units.get(n)!r}")
        v = vtk_to_numpy(a)
        check(v.min() >= -1e-9 and v.max() <= 1 + 1e-9, f"{where}: {n} outside 0..1")
        total += v
    err = float(np.max(np.abs(total - 1))) if vf else 1.0
    check(err < 1e-6, f"{where}: volume fractions sum to 1 +- {err}")
    gel = [n for n in vf if n != "vf_void"]
    gel_max = float(arr(cd, gel[0]).max()) if gel else 0
    p = cd.GetArray("pressure")
    if check(p is not None, f"{where}: pressure missing"):
        check(units.get("pressure") == "Pa", f"{where}: unit of pressure {units.get('pressure')!r}")
        pv = vtk_to_numpy(p)
        check(np.all(np.isfinite(pv)) and np.abs(pv).max() < 1e10, f"{where}: pressure not sane")
        check(pv.min() >= ctx["p_cutoff"] - 1e-9, f"{where}: pressure {pv.min()} below the cutoff")
    rho = cd.GetArray("density")
    if ctx["density_expected"]:
        check(rho is not None, f"{where}: density missing")
    if rho is not None:
        check(units.get("density") == "kg/m^3", f"{where}: unit of density")
        r = vtk_to_numpy(rho)
        check(r.min() >= 0 and r.max() < 10 * ctx["rho0"], f"{where}: density {r.min()}..{r.max()}")
    v = pd.GetArray("velocity")
    if check(v is not None, f"{where}: point array velocity missing"):
        check(v.GetNumberOfComponents() == 3 and v.GetNumberOfTuples() == npnt,
              f"{where}: velocity shape")
        check(units.get("velocity") == "m/s", f"{where}: unit of velocity")
        vm = float(np.max(np.linalg.norm(vtk_to_numpy(v), axis=1)))
        check(vm <= 5 * ctx["v0"], f"{where}: |velocity| max {vm} > 5 V0")
    return {"cycle": cycle, "gel": gel[0] if gel else None, "gel_max": gel_max,
            "arrays": (pd.GetNumberOfArrays(), cd.GetNumberOfArrays())}


# --- ParaView side -----------------------------------------------------------------------------


def fetch_at(proxy, t):
    """The reader's output at time t, moved to the client (ForceTime: Fetch alone updates at the
    pipeline's current time, not at t)."""
    from paraview import simple, servermanager

    ft = simple.ForceTime(Input=proxy, ForcedTime=t, IgnorePipelineTime=1)
    data = servermanager.Fetch(ft)
    simple.Delete(ft)
    return data


def blocks(mb):
    """(name, leaf data set) of a PVD reader's multiblock: block names come from the .pvd `name`."""
    out = []
    for i in range(mb.GetNumberOfBlocks()):
        b = mb.GetBlock(i)
        name = mb.GetMetaData(i).Get(mb.NAME()) if mb.HasMetaData(i) else None
        while b is not None and b.IsA("vtkMultiBlockDataSet") and b.GetNumberOfBlocks() == 1:
            b = b.GetBlock(0)
        out.append((name, b))
    return out


def run_context(run_dir):
    with open(os.path.join(run_dir, "case.toml"), "rb") as f:
        case = tomllib.load(f)
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    kind = case["target"]["kind"]
    ctx = {
        "kind": kind,
        "v0": case["projectile"]["velocity_m_s"],
        "rho0": case["projectile"]["density_kg_m3"],
        "p_cutoff": case["projectile"].get("resolved", {}).get("pressure_cutoff_Pa", -1e12),
        "cell_size": case["euler"]["cell_size_m"],
        "cells": tuple(int(c) for c in summary["grid"]["cells"].split(" x ")),
        # Both drivers write the same grid arrays (driver/euler_frame.cpp).
        "density_expected": True,
    }
    if kind != "rigid_plate":
        ctx["elements"] = summary["shell"]["elements"]
        ctx["eroded_final"] = summary.get("eroded_elements")
        ctx["layers"] = case["target"].get("layers", 1)
        ctx["side"] = case["target"].get("side_m", 1.0)
    return ctx


def check_run(run_dir, images_dir, docs_image):
    from paraview import simple

    run_dir = os.path.abspath(run_dir)
    print(f"== {run_dir}", flush=True)
    ctx = run_context(run_dir)
    entries = pvd_entries(run_dir)
    check(entries, f"{run_dir}: results.pvd lists no frames")
    shell_e = [e for e in entries if e["part"] == 0]
    grid_e = [e for e in entries if e["part"] == 1]
    for e in entries:
        ok = (e["part"], e["name"], os.path.splitext(e["file"])[1]) in (
            (0, "shell", ".vtu"), (1, "euler", ".vti"))
        check(ok, f"{run_dir}: pvd entry {e} has an unexpected part/name/extension")
        check(os.path.isfile(os.path.join(run_dir, e["file"])), f"{run_dir}: {e['file']} missing")
    times = sorted({e["t"] for e in entries})
    for part in (shell_e, grid_e):
        ts = [e["t"] for e in part]
        check(ts == sorted(set(ts)), f"{run_dir}: times of one part not strictly increasing")
    if ctx["kind"] == "rigid_plate":
        check(not shell_e and len(grid_e) == len(times),
              f"{run_dir}: rigid plate must list euler only")
    else:
        check([e["t"] for e in shell_e] == [e["t"] for e in grid_e] == times,
              f"{run_dir}: shell and euler frames do not share the time steps")

    with StderrCapture(run_dir) as cap:
        # 1. Every frame through the reader ParaView picks for its extension.
        initial = None
        per_file = {}
        for e in entries:
            path = os.path.join(run_dir, e["file"])
            if e["part"] == 0:
                r = simple.XMLUnstructuredGridReader(FileName=[path])
            else:
                r = simple.XMLImageDataReader(FileName=[path])
            r.UpdatePipelineInformation()
            # The reader takes the frame's time from its TimeValue field data.
            ts = r.TimestepValues
            ts = list(ts) if isinstance(ts, (list, tuple)) or hasattr(ts, "__len__") else [ts]
            check(ts == [e["t"]], f"{e['file']}: reader time steps {ts} != [{e['t']}]")
            r.UpdatePipeline()
            ds = simple.servermanager.Fetch(r)
            where = e["file"]
            if e["part"] == 0:
                info = check_shell(ds, ctx, where, e["t"], initial)
                if initial is None:
                    initial = info["points"]
            else:
                info = check_grid(ds, ctx, where, e["t"])
            per_file[e["file"]] = info
            simple.Delete(r)

        # 2. The collection: time steps, blocks, and the same frames as read one by one.
        r = simple.PVDReader(FileName=os.path.join(run_dir, "results.pvd"))
        r.UpdatePipelineInformation()
        steps = list(r.TimestepValues)
        check(steps == times, f"{run_dir}: PVDReader time steps {steps} != results.pvd {times}")
        for t in steps:
            data = fetch_at(r, t)
            files = {e["name"]: e["file"] for e in entries if e["t"] == t}
            if ctx["kind"] == "rigid_plate":
                found = [("euler", data)]
            else:
                if not check(data.IsA("vtkMultiBlockDataSet"), f"pvd t={t}: not a multiblock"):
                    continue
                found = blocks(data)
                check([n for n, _ in found] == ["shell", "euler"],
                      f"pvd t={t}: blocks {[n for n, _ in found]} != ['shell', 'euler']")
            for name, ds in found:
                where = f"pvd t={t} block {name}"
                if not check(ds is not None and name in files, f"{where}: no data"):
                    continue
                if name == "shell":
                    info = check_shell(ds, ctx, where, t, initial)
                else:
                    info = check_grid(ds, ctx, where, t)
                check(info.get("cycle") == per_file[files[name]].get("cycle"),
                      f"{where}: cycle differs from {files[name]} read alone")
        last = fetch_at(r, steps[-1])
        if ctx["kind"] != "rigid_plate":
            final = dict(blocks(last))["shell"]
            n_er = int(arr(final.GetCellData(), "eroded").sum())
            check(n_er == ctx["eroded_final"],
                  f"{run_dir}: {n_er} eroded cells in the last frame, summary.json says "
                  f"{ctx['eroded_final']}")
            revealed = eroded_recipe(r, steps[-1])
            check(revealed == (0, ctx["eroded_final"]),
                  f"{run_dir}: Threshold on eroded found {revealed[0]} cells with the ghost array "
                  f"and {revealed[1]} without it, expected 0 and {ctx['eroded_final']}")
        images = render(r, ctx, steps, run_dir, images_dir, docs_image)
        simple.Delete(r)

    g = per_file[grid_e[0]["file"]]
    fact(f"{os.path.basename(run_dir)} ({ctx['kind']}): {len(steps)} time steps "
         f"{steps[0]:.6g}..{steps[-1]:.6g} s = results.pvd; {len(entries)} files read alone and "
         f"through PVDReader; ParaView messages: {cap.count}")
    fact(f"  euler: {ctx['cells']} cells, {g['arrays'][1]} cell + {g['arrays'][0]} point arrays, "
         f"{g['gel']} max {g['gel_max']:.3f} at the first frame")
    if shell_e:
        s0 = per_file[shell_e[-1]["file"]]
        fact(f"  shell: {ctx['elements']} VTK_QUAD cells, {s0['arrays'][1]} cell + "
             f"{s0['arrays'][0]} point arrays, last frame: damage_mean max "
             f"{s0['damage_max']:.3f}, {s0['eroded']} eroded (hidden; Threshold finds them "
             f"after Pass Arrays drops vtkGhostType)")
    for path, n, frac in images:
        fact(f"  image {path}: {frac * 100:.1f} % non-background pixels, {n} colours")


def eroded_recipe(reader, t):
    """docs/results.md's recipe for inspecting eroded elements: Threshold on `eroded` finds none
    while vtkGhostType hides them, all of them once Pass Arrays has dropped it."""
    from paraview import simple

    shell = simple.ExtractBlock(Input=reader, Selectors=["/Root/shell"])
    shell.UpdatePipeline(t)
    found = []
    for drop in (False, True):
        src = shell
        if drop:
            names = [a.GetName() for a in shell.CellData if a.GetName() != "vtkGhostType"]
            src = simple.PassArrays(Input=shell, CellDataArrays=names,
                                    PointDataArrays=[a.GetName() for a in shell.PointData])
        th = simple.Threshold(Input=src, Scalars=["CELLS", "eroded"], LowerThreshold=1,
                              UpperThreshold=1)
        th.UpdatePipeline(t)
        found.append(th.GetDataInformation().GetNumberOfCells())
    return tuple(found)


BACKGROUND = [1.0, 1.0, 1.0]


def image_stats(path):
    """(distinct colours, fraction of pixels that differ from the background)."""
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    rd = vtkPNGReader()
    rd.SetFileName(path)
    rd.Update()
    img = rd.GetOutput()
    px = vtk_to_numpy(img.GetPointData().GetScalars())[:, :3].astype(int)
    bg = np.array([round(c * 255) for c in BACKGROUND])
    fg = np.any(np.abs(px - bg) > 3, axis=1)
    colours = len(np.unique(px[fg], axis=0)) if fg.any() else 0
    return colours, float(fg.mean())


def dark_bar(lut, view, title):
    from paraview import simple

    bar = simple.GetScalarBar(lut, view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.RangeLabelFormat = "%-#.2g"


def new_view(t, size):
    from paraview import simple

    v = simple.CreateView("RenderView")
    v.ViewSize = size
    v.ViewTime = t
    v.OrientationAxesVisibility = 0
    v.UseColorPaletteForBackground = 0
    v.Background = BACKGROUND
    return v


def gelatin_source(reader, kind_is_rigid):
    from paraview import simple

    if kind_is_rigid:
        return reader
    return simple.ExtractBlock(Input=reader, Selectors=["/Root/euler"])


def render(reader, ctx, steps, run_dir, images_dir, docs_image):
    """The damage fringe (coupled runs) and the gelatin volume fraction on the y = 0 section."""
    from paraview import simple

    os.makedirs(images_dir, exist_ok=True)
    tag = os.path.basename(run_dir.rstrip("/"))
    rigid = ctx["kind"] == "rigid_plate"
    out = []
    grid = gelatin_source(reader, rigid)
    # The gelatin array is vf_<projectile material>.
    t_mid = steps[len(steps) // 2]
    grid.UpdatePipeline(t_mid)
    gel = [a.GetName() for a in grid.CellData if a.GetName().startswith("vf_")
           and a.GetName() != "vf_void"][0]

    # 1. gelatin volume fraction on the section through the axis, half-way through the run.
    v = new_view(t_mid, [900, 700])
    sl = simple.Slice(Input=grid)
    sl.SliceType = "Plane"
    b = grid.GetDataInformation().GetBounds()
    # Through the axis (y = 0), or half a cell inside when the model's grid starts there.
    y_cut = 0.0 if b[2] < 0.0 < b[3] else b[2] + 0.5 * ctx["cell_size"]
    sl.SliceType.Origin = [0, y_cut, 0]
    sl.SliceType.Normal = [0, 1, 0]
    d = simple.Show(sl, v)
    simple.ColorBy(d, ("CELLS", gel))
    lut = simple.GetColorTransferFunction(gel)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    d.SetScalarBarVisibility(v, True)
    dark_bar(lut, v, f"{gel} [1]")
    v.CameraPosition = [0, -1, 0]
    v.CameraFocalPoint = [0, 0, 0]
    v.CameraViewUp = [0, 0, 1]
    v.ResetCamera()
    path = os.path.join(images_dir, f"paraview_{tag}_{gel}.png")
    simple.SaveScreenshot(path, v, ImageResolution=[900, 700])
    n, frac = image_stats(path)
    check(frac > 0.05 and n >= 16, f"{path}: looks blank ({frac:.3f} non-background, {n} colours)")
    out.append((path, n, frac))
    simple.Delete(v)

    if rigid:
        return out
    # 2. damage fringe on the deformed plate with the gelatin's 0.5 surface, at the last frame.
    t = steps[-1]
    v = new_view(t, [1200, 900])
    shell = simple.ExtractBlock(Input=reader, Selectors=["/Root/shell"])
    ds = simple.Show(shell, v)
    simple.ColorBy(ds, ("CELLS", "damage_mean"))
    lut = simple.GetColorTransferFunction("damage_mean")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    ds.SetScalarBarVisibility(v, True)
    dark_bar(lut, v, "damage_mean [1]")
    c2p = simple.CellDatatoPointData(Input=grid)
    ct = simple.Contour(Input=c2p, ContourBy=["POINTS", gel], Isosurfaces=[0.5])
    dc = simple.Show(ct, v)
    simple.ColorBy(dc, None)
    dc.DiffuseColor = [0.85, 0.55, 0.45]
    dc.Opacity = 0.6
    # From behind the plate (the projectile travels along -z): the rear face, the hole and the
    # gelatin that went through it.
    v.CameraPosition = [0.9, -1.1, -0.9]
    v.CameraFocalPoint = [0, 0, -0.05]
    v.CameraViewUp = [0, 0, 1]
    v.ResetCamera()
    v.CameraParallelScale = 0.3
    text = simple.Text(Text=f"{tag}: t = {t * 1e3:.3f} ms (ParaView)")
    simple.Show(text, v).FontSize = 14
    simple.Show(text, v).Color = [0, 0, 0]
    path = os.path.join(images_dir, f"paraview_{tag}_damage_mean.png")
    simple.SaveScreenshot(path, v, ImageResolution=[1200, 900])
    n, frac = image_stats(path)
    check(frac > 0.05 and n >= 16, f"{path}: looks blank ({frac:.3f} non-background, {n} colours)")
    out.append((path, n, frac))
    if docs_image:
        simple.SaveScreenshot(docs_image, v, ImageResolution=[800, 600], CompressionLevel="9")
        out.append((docs_image, *image_stats(docs_image)))
    simple.Delete(v)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+",
                    help="result folders (with results.pvd, case.toml, summary.json)")
    ap.add_argument("--images", default=None, help="where the screenshots go (default RUN/images)")
    ap.add_argument("--docs-image", default=None, help="also save the damage image here (800x600)")
    args = ap.parse_args()
    from paraview import servermanager

    version = servermanager.vtkSMProxyManager.GetParaViewSourceVersion()
    print(version, flush=True)
    for run in args.runs:
        try:
            check_run(run, args.images or os.path.join(run, "images"), args.docs_image)
        except Exception as exc:  # a crash in the check is a failure, not a pass
            import traceback

            traceback.print_exc()
            fail(f"{run}: {type(exc).__name__}: {exc}")
    print(f"{version}: {len(failures)} failure(s)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
