#!/usr/bin/python3
"""Opens the main job's VTK XML files with VTK's own reader (Debian python3-vtk9) and
checks them against what the physics requires, not against numbers the job printed:

  stress.vtp    every array named in docs/outputs.md with its component count; symmetric
                9-component tensors (2D: the out-of-plane entries 0; 3D: the six independent
                components all present and not all zero); principal values equal to
                numpy's eigenvalues; the virial: sum_i M_i = -sum x (x) f_ext, so that the
                Zhou tensors summed over the tablet give sigma*_xx over the body = -2 times
                the reaction-weighted |x| / R of the loaded zones (between 0.85 and 1); the
                halo stress at the particle nearest the centre near Hondros' -3 and +1.
  fracture.pvd  (with --series) times strictly increasing, each file's field data time
                equal to its timestep; the bonds cells unchanged; broken bonds present at
                the end, their number equal to the summary's and to broken_bonds.csv's
                rows (the same bond ids); breaking_time finite exactly on the broken bonds
                and not after the snapshot; every intact beam below its strength
                (criterion_ratio < 1, beam criterion); the broken count never decreasing.

usage: /usr/bin/python3 scripts/check_main_job_vtp.py OUT [--series]   (exit 0 when all hold)
"""
import csv
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

from vtp_reader import read, vtk_to_numpy  # noqa: E402 (VTK, or the package to install)



def array(data, name, components, path):
    a = data.GetArray(name)
    assert a is not None, f"{path}: no array '{name}'"
    assert a.GetNumberOfComponents() == components, \
        f"{path}: '{name}' has {a.GetNumberOfComponents()} components, expected {components}"
    v = vtk_to_numpy(a)
    return v.reshape(len(v), -1) if components > 1 else v


def field(d, name, path):
    a = d.GetFieldData().GetArray(name)
    assert a is not None, f"{path}: no field data '{name}'"
    return a.GetValue(0)


def check_tensor(t9, principal, dim, name, path):
    """Symmetric, 2D out-of-plane entries 0, 3D all six components present, principal values
    the eigenvalues largest first."""
    t = t9.reshape(-1, 3, 3)
    assert np.all(np.isfinite(t)), f"{path}: {name} has non-finite values"
    scale = max(np.abs(t).max(), 1e-300)
    assert np.abs(t - t.transpose(0, 2, 1)).max() <= 1e-12 * scale, f"{path}: {name} is not symmetric"
    if dim == 2:
        assert np.all(t[:, 2, :] == 0) and np.all(t[:, :, 2] == 0), f"{path}: 2D {name} has out-of-plane entries"
    else:
        for (r, c), label in zip([(0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2)], ["xx", "yy", "zz", "xy", "yz", "xz"]):
            assert np.abs(t[:, r, c]).max() > 1e-6 * scale, f"{path}: 3D {name} has no {label} component"
    assert principal.shape[1] == dim, f"{path}: {name}_principal has {principal.shape[1]} components, expected {dim}"
    ev = np.linalg.eigvalsh(t[:, :dim, :dim])[:, ::-1]
    assert np.abs(ev - principal).max() <= 1e-9 * scale, f"{path}: {name}_principal differs from the eigenvalues"


def check_common(d, path, dim, n_bonds):
    n = d.GetNumberOfPoints()
    pd, cd = d.GetPointData(), d.GetCellData()
    assert np.array_equal(array(pd, "id", 1, path), np.arange(n)), f"{path}: id is not 0 .. n-1"
    assert np.all(array(pd, "radius", 1, path) > 0), f"{path}: a radius is not > 0"
    group = array(pd, "group", 1, path)
    assert set(np.unique(group)) <= {0, 1, 2} and 1 in group and 2 in group, f"{path}: groups {np.unique(group)}"
    for v in ("velocity", "displacement"):
        a = array(pd, v, 3, path)
        if dim == 2:
            assert np.all(a[:, 2] == 0), f"{path}: 2D {v} has a z component"
    assert d.GetNumberOfLines() == n_bonds and d.GetNumberOfCells() == n_bonds, \
        f"{path}: {d.GetNumberOfLines()} lines, {d.GetNumberOfCells()} cells for {n_bonds} bonds"
    moment = 1 if dim == 2 else 3
    for name, k in (("normal_force", 1), ("moment_i", moment), ("moment_j", moment), ("beam_stress", 1), ("broken", 1)):
        assert np.all(np.isfinite(array(cd, name, k, path))), f"{path}: {name} has non-finite values"
    return n


def check_static(out, js):
    path = os.path.join(out, "stress.vtp")
    dim = js["dim"]
    d = read(path)
    n = check_common(d, path, dim, js["bonds"])
    assert n == js["particles"], f"{path}: {n} points, the summary has {js['particles']} particles"
    pd = d.GetPointData()
    x = vtk_to_numpy(d.GetPoints().GetData())
    r = array(pd, "radius", 1, path)
    for name in ("zhou_stress_star", "halo_stress_star"):
        check_tensor(array(pd, name, 9, path), array(pd, name + "_principal", dim, path), dim, name, path)
    # virial: sum over particles of M = s* (F / (pi R h)) v / phi; sum M_xx = -2 F xbar
    R, h, phi = js["R"], js["h"], js["phi"]
    vol = math.pi * r ** 2 * h if dim == 2 else 4 / 3 * math.pi * r ** 3
    zs = array(pd, "zhou_stress_star", 9, path).reshape(-1, 3, 3)
    ratio = -(zs[:, 0, 0] * vol).sum() / (phi * math.pi * R * R * h) / 2
    assert 0.85 < ratio <= 1 + 1e-9, f"{path}: sum of Zhou sigma*_xx gives |x|/R of the loaded zones = {ratio}, not in (0.85, 1]"
    # the halo stress near the centre against Hondros' point-load values (-3, +1); the
    # halo reads the field within a few per cent at the default size, the loose bound
    # allows for a small test tablet and the distance to the exact centre
    c = np.argmin(np.hypot(x[:, 0], x[:, 1]) + (np.abs(x[:, 2] - 0.0) if dim == 3 else 0))
    hs = array(pd, "halo_stress_star", 9, path).reshape(-1, 3, 3)[c]
    assert abs(hs[0, 0] + 3) < 0.6 and abs(hs[1, 1] - 1) < 0.3, \
        f"{path}: halo stress at the centre particle {hs[0, 0]:.3f}, {hs[1, 1]:.3f}, not near -3, +1"
    assert abs(field(d, "load", path) - js["F"]) <= 1e-12 * js["F"], f"{path}: field load differs from the summary's F"
    print(f"{path}: {n} particles, {js['bonds']} bonds; virial |x|/R = {ratio:.4f}; centre halo {hs[0, 0]:.3f}, {hs[1, 1]:.3f}")


def check_series(out, js):
    pvd = os.path.join(out, "fracture.pvd")
    sets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    assert len(sets) >= 2, f"{pvd}: {len(sets)} snapshots"
    times = [float(s.get("timestep")) for s in sets]
    assert all(b > a for a, b in zip(times, times[1:])), f"{pvd}: times do not increase"
    dim = js["dim"]
    lines0, last_broken = None, -1
    for s, t in zip(sets, times):
        path = os.path.join(out, s.get("file"))
        d = read(path)
        check_common(d, path, dim, js["bonds"])
        pd, cd = d.GetPointData(), d.GetCellData()
        for name in ("zhou_stress", "halo_stress"):
            check_tensor(array(pd, name, 9, path), array(pd, name + "_principal", dim, path), dim, name, path)
        assert field(d, "time", path) == t, f"{path}: field time {field(d, 'time', path)} != timestep {t}"
        for name in ("load", "step", "delta", "broken_bonds"):
            field(d, name, path)
        lines = vtk_to_numpy(d.GetLines().GetConnectivityArray())
        if lines0 is None:
            lines0 = lines
        assert np.array_equal(lines, lines0), f"{path}: the bond cells differ from the first snapshot's"
        broken = array(cd, "broken", 1, path).astype(bool)
        tb = array(cd, "breaking_time", 1, path)
        ratio = array(cd, "criterion_ratio", 1, path)
        assert np.array_equal(np.isfinite(tb), broken), f"{path}: breaking_time is not finite exactly on the broken bonds"
        assert np.all(tb[broken] <= t), f"{path}: a bond broke after the snapshot's time"
        assert np.all(np.isnan(ratio[broken])), f"{path}: a broken bond has a criterion ratio"
        if js.get("criterion", "beam") == "beam":
            assert np.all(ratio[~broken] < 1), f"{path}: an intact beam at or above its strength ({ratio[~broken].max()})"
        assert broken.sum() == field(d, "broken_bonds", path), f"{path}: broken cells != field broken_bonds"
        assert broken.sum() >= last_broken, f"{path}: fewer broken bonds than in the snapshot before"
        last_broken = broken.sum()
    assert last_broken > 0, f"{pvd}: no broken bond in the last snapshot"
    if not js.get("interrupted"):
        assert last_broken == js["broken_bonds"], f"{pvd}: {last_broken} broken in the last snapshot, summary {js['broken_bonds']}"
    with open(os.path.join(out, "broken_bonds.csv")) as f:
        rows = list(csv.DictReader(f))
    ids = sorted(int(float(row["bond"])) for row in rows)
    assert len(ids) >= last_broken, f"broken_bonds.csv: {len(ids)} rows, {last_broken} broken in the last snapshot"
    if not js.get("interrupted"):
        assert ids == sorted(np.flatnonzero(broken).tolist()), "broken_bonds.csv: bond ids differ from the broken cells"
    print(f"{pvd}: {len(sets)} snapshots up to t = {times[-1]:.4g} s, {last_broken} broken bonds")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    with open(os.path.join(out, "summary.json")) as f:
        js = json.load(f)
    check_static(out, js)
    if "--series" in sys.argv[2:]:
        check_series(out, js)


if __name__ == "__main__":
    main()
