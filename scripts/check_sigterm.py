#!/usr/bin/python3
"""Stops a small 2D main-job run to failure at random moments and checks that every file
it leaves in --out is complete and valid, or absent:

  summary.json     parses as JSON; once the run to failure has started it holds the
                   static part's results (F, sigma_xx_center, sigma_yy_center); after a
                   handled SIGTERM it says interrupted = true and stop_signal = 15
  *.csv            a header, then rows with one number per column
  fracture.pvd     parses as XML, every listed snapshot exists, times increase
  *.vtp            every one opens with VTK's reader (python3-vtk9), listed or not
  *.tmp            a file being written when the process died; the only kind of file
                   allowed to be partial (it is never read, and the next run replaces it)

Trials: SIGTERM at a random moment after the run to failure started (the run must write
its files and exit with 128 + 15), SIGTERM at a random moment from the start (during the
static part the default action ends the process), and SIGKILL after the run to failure
started (nothing can be written then: the atomic writes alone must keep the files whole).
The moments are drawn from --seed (default: the clock), printed so that a failure can be
replayed.

usage: /usr/bin/python3 scripts/check_sigterm.py EXE OUT [--seed S] [-- job options]
"""
import csv
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

from vtp_reader import read  # noqa: E402 (VTK, or the package to install)


def read_vtp(path):
    out = read(path)
    assert out.GetNumberOfPoints() > 0, f"{path}: no points"


def check_binary(path):
    """A checkpoint (.bmds) or packing (.bmdp): its trailing FNV-1a hash covers every byte."""
    with open(path, "rb") as f:
        data = f.read()
    assert len(data) > 16 and data[:8] in (b"BMDMSTAT", b"BMDMPACK"), f"{path}: not a beamdem file"
    h = 14695981039346656037
    for c in data[:-8]:
        h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    assert h == int.from_bytes(data[-8:], "little"), f"{path}: checksum mismatch (a partial file)"


def check_folder(out, fracture_started, handled):
    """Every file complete and valid or absent; returns what was found."""
    found = sorted(os.listdir(out)) if os.path.isdir(out) else []
    for name in found:
        path = os.path.join(out, name)
        if name.endswith(".tmp"):
            continue
        if name.endswith(".json"):
            with open(path) as f:
                json.load(f)
        elif name.endswith(".csv"):
            with open(path) as f:
                rows = list(csv.reader(f))
            assert rows, f"{path}: empty"
            for k, row in enumerate(rows[1:], 2):
                assert len(row) == len(rows[0]), f"{path}: line {k} has {len(row)} fields for {len(rows[0])} columns"
                [float(v) for v in row]
            assert open(path).read().endswith("\n"), f"{path}: the last line is cut"
        elif name.endswith(".pvd"):
            sets = ET.parse(path).getroot().findall("./Collection/DataSet")
            times = [float(s.get("timestep")) for s in sets]
            assert all(b > a for a, b in zip(times, times[1:])), f"{path}: times do not increase"
            for s in sets:
                assert os.path.exists(os.path.join(out, s.get("file"))), f"{path}: lists a missing {s.get('file')}"
        elif name.endswith(".vtp"):
            read_vtp(path)
        elif name.endswith(".bmds") or name.endswith(".bmdp"):
            check_binary(path)
        elif not name.endswith(".png"):
            raise AssertionError(f"{path}: a file the check does not know")
    if fracture_started:
        path = os.path.join(out, "summary.json")
        assert os.path.exists(path), f"{out}: the run to failure started, but the static summary is gone"
        with open(path) as f:
            js = json.load(f)
        for key in ("F", "sigma_xx_center", "sigma_yy_center"):
            assert key in js, f"{path}: the static key {key} is missing"
        if handled:
            assert js.get("interrupted") is True and js.get("stop_signal") == signal.SIGTERM, \
                f"{path}: interrupted = {js.get('interrupted')}, stop_signal = {js.get('stop_signal')}"
    return found


def trial(exe, out, job, sig, after_start, delay):
    """Starts the job, waits until the run to failure has started (after_start) or not,
    sleeps `delay` s, sends `sig`; returns (exit status, whether the run to failure had
    started when the signal was sent)."""
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.Popen([exe, "--no-plot", "--to-failure", "--snapshots", "2", "--out", out] + job,
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    curve = os.path.join(out, "fracture_curve.csv")
    t0 = time.monotonic()
    if after_start:
        while not os.path.exists(curve) and p.poll() is None:
            if time.monotonic() - t0 > 120:
                p.kill()
                raise AssertionError("the run to failure did not start within 120 s")
            time.sleep(0.005)
    time.sleep(delay)
    started = os.path.exists(curve)
    if p.poll() is None:
        p.send_signal(sig)
    _, err = p.communicate(timeout=120)
    return p.returncode, started, err


def main():
    args = sys.argv[1:]
    job = []
    if "--" in args:
        job = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    if len(args) < 2:
        sys.exit(__doc__)
    exe, out = args[0], args[1]
    seed = int(args[args.index("--seed") + 1]) if "--seed" in args else int(time.time() * 1000) % 1000000
    rng = random.Random(seed)
    print(f"check_sigterm.py: seed {seed} (--seed {seed} replays these moments)")
    job = job or ["--particles", "2000"]
    trials = [("sigterm_fracture", signal.SIGTERM, True, rng.uniform(0, 1.5)),
              ("sigterm_any", signal.SIGTERM, False, rng.uniform(0, 2.0)),
              ("sigkill_fracture", signal.SIGKILL, True, rng.uniform(0, 1.5))]
    for name, sig, after_start, delay in trials:
        d = os.path.join(out, name)
        rc, started, err = trial(exe, d, job, sig, after_start, delay)
        ok = {0, -sig} | ({128 + sig} if sig == signal.SIGTERM else set())
        assert rc in ok, f"{name}: exit status {rc}, expected one of {sorted(ok)}\n{err}"
        handled = rc == 128 + signal.SIGTERM
        if handled:
            assert "stopped by signal 15" in err, f"{name}: no message on stderr after SIGTERM\n{err}"
        found = check_folder(d, started or handled or rc == 0, handled)
        state = "finished before the signal" if rc == 0 else ("stopped cleanly" if handled else "killed")
        print(f"  {name}: {signal.Signals(sig).name} after {delay:.3f} s{' from the start of the run to failure' if after_start else ''}: "
              f"{state} (exit {rc}), {len(found)} files, all complete"
              + (f" ({sum(n.endswith('.tmp') for n in found)} .tmp left)" if any(n.endswith('.tmp') for n in found) else ""))


if __name__ == "__main__":
    main()
