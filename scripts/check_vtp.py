#!/usr/bin/python3
"""Opens the .vtp files and the .pvd series written by test_io_vtp "[reader]" with VTK's
own XML reader (Debian python3-vtk9) and checks them against the closed forms the test
wrote: a 3 x 3 (2D) or 2 x 2 x 2 (3D) unit lattice stretched by 1.01, nearest-neighbour
bonds, the tensor field sigma(x) below, and per-bond values that follow from the ends.

usage: /usr/bin/python3 scripts/check_vtp.py DIR      (exit 0 when every check holds)
"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

from vtp_reader import read, vtk_to_numpy  # noqa: E402 (VTK, or the package to install)


def sigma(x, y, z):
    """The test's tensor field: six distinct independent components in 3D."""
    return np.array([[1 + x, 0.4 + x * y, 0.6 + x * z],
                     [0.4 + x * y, 2 + y, 0.5 + y * z],
                     [0.6 + x * z, 0.5 + y * z, 3 + z]])


def lattice(dim):
    m, n = (3, 9) if dim == 2 else (2, 8)
    ref = np.array([[k % m, (k // m) % m, (k // (m * m)) if dim == 3 else 0] for k in range(n)], float)
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if np.linalg.norm(ref[i] - ref[j]) < 1.01]
    return ref, pairs



def arr(data, name):
    a = data.GetArray(name)
    assert a is not None, f"no array {name}"
    return vtk_to_numpy(a)


def check_snapshot(path, dim, time=0.0, step=0):
    out = read(path)
    ref, pairs = lattice(dim)
    n = len(ref)
    assert out.GetNumberOfPoints() == n, (path, out.GetNumberOfPoints(), n)
    x = vtk_to_numpy(out.GetPoints().GetData())
    assert np.allclose(x, 1.01 * ref, rtol=0, atol=1e-14), path
    pd = out.GetPointData()
    assert np.array_equal(arr(pd, "id"), np.arange(n))
    assert np.allclose(arr(pd, "radius"), 0.5)
    assert np.array_equal(arr(pd, "group"), np.arange(n) % 2)
    assert np.allclose(arr(pd, "displacement"), 0.01 * ref, atol=1e-14)
    v = arr(pd, "velocity")
    assert np.allclose(v[:, :dim], 0.5 * np.arange(n)[:, None]) and not v[:, dim:].any()
    # the tensor: VTK sees a 9-component tensor attribute with the closed-form values
    assert pd.GetTensors() is not None and pd.GetTensors().GetName() == "zhou_stress", path
    s = arr(pd, "zhou_stress").reshape(n, 3, 3)
    expect = np.array([sigma(*p) for p in x])
    if dim == 2:
        expect[:, 2, :] = 0
        expect[:, :, 2] = 0
    assert np.allclose(s, expect, rtol=1e-15, atol=0), path
    if dim == 3:  # all six independent components present and distinct at a point with x y z != 0
        k = int(np.argmax(x.prod(axis=1)))
        six = [s[k, 0, 0], s[k, 1, 1], s[k, 2, 2], s[k, 0, 1], s[k, 1, 2], s[k, 0, 2]]
        assert len(set(np.round(six, 12))) == 6 and min(abs(np.array(six))) > 0, six
        assert np.allclose(s, s.transpose(0, 2, 1)), "not symmetric"
    pr = arr(pd, "zhou_stress_principal").reshape(n, dim)
    eig = np.array([np.sort(np.linalg.eigvalsh(expect[k][:dim, :dim]))[::-1] for k in range(n)])
    assert np.allclose(pr, eig, rtol=1e-12, atol=1e-12), (path, pr, eig)
    # bonds: one line cell per nearest-neighbour pair, in order, with per-bond data
    assert out.GetNumberOfLines() == len(pairs) == out.GetNumberOfCells() == 12, path
    lines = out.GetLines()
    got = []
    for c in range(out.GetNumberOfCells()):
        ids = out.GetCell(c).GetPointIds()
        got.append((ids.GetId(0), ids.GetId(1)))
    assert got == pairs, (got, pairs)
    assert lines.GetNumberOfCells() == len(pairs)
    cd = out.GetCellData()
    i, j = np.array(pairs).T
    assert np.allclose(arr(cd, "normal_force"), np.linalg.norm(x[i] - x[j], axis=1), rtol=1e-14)
    assert np.allclose(arr(cd, "criterion_ratio"), 0.1 * (i + j))
    broken = (i + j) % 3 == 0
    assert np.array_equal(arr(cd, "broken"), broken.astype(np.uint8))
    assert np.allclose(arr(cd, "breaking_time"), np.where(broken, 1e-3 * i, -1.0))
    fd = out.GetFieldData()
    assert arr(fd, "time")[0] == time and arr(fd, "load")[0] == 2.5 * time and arr(fd, "step")[0] == step, path


def main(d):
    check_snapshot(os.path.join(d, "cluster_2d.vtp"), 2)
    check_snapshot(os.path.join(d, "cluster_3d.vtp"), 3)
    z = os.path.join(d, "cluster_3d_zlib.vtp")
    if os.path.exists(z):
        check_snapshot(z, 3)
    series = ET.parse(os.path.join(d, "series.pvd")).getroot()
    assert series.get("type") == "Collection"
    sets = series.find("Collection").findall("DataSet")
    assert [float(e.get("timestep")) for e in sets] == [0.0, 0.5, 1.0], [e.attrib for e in sets]
    for k, e in enumerate(sets):
        check_snapshot(os.path.join(d, e.get("file")), 2, time=0.5 * k, step=k)
    leftovers = [f for f in os.listdir(d) if f.endswith(".tmp")]
    assert not leftovers, leftovers
    print(f"check_vtp: {d}: 2D, 3D{', 3D zlib' if os.path.exists(z) else ''} and a series of {len(sets)} read by VTK, all checks hold")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
