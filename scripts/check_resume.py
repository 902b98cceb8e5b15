#!/usr/bin/python3
"""A main-job run to failure stopped by SIGTERM and resumed from its checkpoint ends bit
for bit as the run that was never stopped, and a tablet read from a saved packing is the
tablet that was packed.

Runs, on a small 2D disc with the same options:
  whole     packs (saving the packing with --save-packing), solves and loads to failure,
            writing a checkpoint every few points of the loading curve;
  stopped   reads that packing (--packing), and is stopped by SIGTERM at a random moment
            after its first checkpoint (the moment is drawn from --seed, printed);
  resumed   the same command with --resume OUT/stopped/checkpoint.bmds, in the same folder.
Checks: every key of whole's summary but the wall times, the command line and the peak
memory is equal in resumed's (as JSON values: the shortest round-trip decimal of each
double, so equal means equal bits); fracture_curve.csv, broken_bonds.csv, fracture.pvd
and every snapshot it lists are equal byte for byte; resumed's summary says where it
resumed. A checkpoint of other options is refused with exit status 2.

usage: /usr/bin/python3 scripts/check_resume.py EXE OUT [--seed S]
"""
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

VOLATILE = ("command_line", "peak_memory_bytes", "resumed_from", "resumed_at_point")


def fail(message):
    print(f"check_resume.py: {message}", file=sys.stderr)
    sys.exit(1)


def run(cmd, **kw):
    print("+ " + " ".join(cmd), flush=True)
    return subprocess.run(cmd, stdout=subprocess.DEVNULL, **kw)


def main():
    if len(sys.argv) < 3:
        fail("usage: check_resume.py EXE OUT [--seed S]")
    exe, out = sys.argv[1], sys.argv[2]
    seed = int(sys.argv[sys.argv.index("--seed") + 1]) if "--seed" in sys.argv else int(time.time())
    print(f"check_resume.py: seed {seed} (replay with --seed {seed})")
    rng = random.Random(seed)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    packing = os.path.join(out, "tablet.bmdp")
    common = [exe, "--to-failure", "--particles", "1500", "--no-plot", "--snapshots", "4", "--checkpoint", "3"]

    whole = os.path.join(out, "whole")
    r = run(common + ["--save-packing", packing, "--out", whole, "--json", os.path.join(out, "whole.json")])
    if r.returncode != 0:
        fail(f"the uninterrupted run exited with {r.returncode}")

    stopped = os.path.join(out, "stopped")
    cmd = common + ["--packing", packing, "--out", stopped]
    print("+ " + " ".join(cmd), flush=True)
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL)
    checkpoint = os.path.join(stopped, "checkpoint.bmds")
    while not os.path.exists(checkpoint) and p.poll() is None:
        time.sleep(0.02)
    delay = rng.uniform(0, 1.5)
    time.sleep(delay)
    if p.poll() is None:
        p.send_signal(signal.SIGTERM)
        print(f"check_resume.py: SIGTERM {delay:.3f} s after the first checkpoint")
    rc = p.wait()
    if rc not in (0, 128 + signal.SIGTERM):
        fail(f"the stopped run exited with {rc}")
    if not os.path.exists(checkpoint):
        fail(f"{checkpoint}: no checkpoint was written")

    r = run(cmd + ["--resume", checkpoint, "--json", os.path.join(out, "resumed.json")])
    if r.returncode != 0:
        fail(f"the resumed run exited with {r.returncode}")

    with open(os.path.join(out, "whole.json")) as f:
        a = json.load(f)
    with open(os.path.join(out, "resumed.json")) as f:
        b = json.load(f)
    if "resumed_from" not in b:
        fail("the resumed summary does not say it resumed (resumed_from)")
    differ = [k for k in a if k not in VOLATILE and not k.endswith("_seconds") and a[k] != b.get(k)]
    if differ:
        fail("summary keys differ: " + ", ".join(f"{k}: {a[k]} vs {b.get(k)}" for k in differ))
    for name in ("fracture_curve.csv", "broken_bonds.csv", "fracture.pvd"):
        with open(os.path.join(whole, name), "rb") as f, open(os.path.join(stopped, name), "rb") as g:
            if f.read() != g.read():
                fail(f"{name} differs between the uninterrupted and the resumed run")
    sets = ET.parse(os.path.join(whole, "fracture.pvd")).getroot().findall("./Collection/DataSet")
    for s in sets:
        with open(os.path.join(whole, s.get("file")), "rb") as f, open(os.path.join(stopped, s.get("file")), "rb") as g:
            if f.read() != g.read():
                fail(f"snapshot {s.get('file')} differs")
    print(f"check_resume.py: resumed at point {b['resumed_at_point']}; {len(a)} summary keys, the curve, the broken "
          f"bonds and {len(sets)} snapshots equal")

    # a checkpoint of another run (another beam strength) is refused, naming both runs
    r = subprocess.run(cmd + ["--sigma_f", "3e7", "--resume", checkpoint, "--out", os.path.join(out, "other")],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 2 or "written by another run" not in r.stderr:
        fail(f"a foreign checkpoint: exit {r.returncode}, stderr: {r.stderr.strip()}")


if __name__ == "__main__":
    main()
