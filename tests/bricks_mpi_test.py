#!/usr/bin/env python3
"""Bricked frames over mpirun (docs/clusters.md): the image of
`mpirun -np N refsplat render --bricks K` is byte-identical for N = 1 to 4
and to `refsplat render --bricks K` in one process; a rank that cannot read
its scene stops every rank with one message, no image and no hang.

Usage: bricks_mpi_test.py REFSPLAT
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

REFSPLAT = os.path.abspath(sys.argv[1])
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe"]
work = tempfile.mkdtemp(prefix="refsplat-bricks-")
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=300)


def hash_of(stdout):
    m = re.search(r"hash ([0-9a-f]{16})", stdout)
    return m.group(1) if m else None


for example, k in [("tornado", 8), ("tornado-vands", 64), ("tornado-line-bundles", 8)]:
    one = os.path.join(work, f"{example}-{k}.png")
    r = run([REFSPLAT, "render", "--example", example, "--bricks", str(k), "--threads", "1", "-o", one])
    check(r.returncode == 0, f"{example}, {k} bricks, one process: exit {r.returncode} {r.stderr.strip()[-200:]}")
    for n in range(1, 5):
        out = os.path.join(work, f"{example}-{k}-np{n}.png")
        r = run([*MPIRUN, "-np", str(n), REFSPLAT, "render", "--example", example, "--bricks", str(k), "--threads", "1",
                 "-o", out])
        ranks = len(re.findall(r"^  rank \d+:", r.stdout, re.M))
        check(r.returncode == 0 and ranks == n, f"{example}, {k} bricks, np {n}: exit {r.returncode}, {ranks} rank lines "
              f"{r.stderr.strip()[-200:]}")
        same = os.path.exists(out) and open(out, "rb").read() == open(one, "rb").read()
        check(same, f"{example}, {k} bricks, np {n}: hash {hash_of(r.stdout)}, the same bytes as one process's")

# One rank's data file missing: every rank stops, one message, no image.
good = os.path.join(work, "good.json")
bad = os.path.join(work, "bad.json")
with open(good, "w") as f:
    f.write("{}")
with open(bad, "w") as f:
    f.write('{"data": {"file": "missing.nc"}}')
out = os.path.join(work, "x.png")
r = run([*MPIRUN, "-np", "1", REFSPLAT, "render", good, "--bricks", "8", "-o", out, ":",
         "-np", "2", REFSPLAT, "render", bad, "--bricks", "8", "-o", out])
errors = [line for line in r.stderr.splitlines() if line.startswith("refsplat:")]
check(r.returncode != 0 and errors == [f"refsplat: error: rank 1: {os.path.join(work, 'missing.nc')}: no such file"] and not os.path.exists(out),
      f"ranks 1 and 2 without their data: exit {r.returncode}, messages {errors}, no image")

r = run([*MPIRUN, "-np", "2", REFSPLAT, "render", "--example", "tornado", "-o", out])
errors = [line for line in r.stderr.splitlines() if line.startswith("refsplat:")]
check(r.returncode != 0 and len(errors) == 1 and "--bricks" in errors[0] and not os.path.exists(out),
      f"render on 2 ranks without --bricks: {errors}")

shutil.rmtree(work, ignore_errors=True)
if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("all passed")
