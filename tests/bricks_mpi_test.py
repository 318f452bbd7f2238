#!/usr/bin/env python3
"""Bricked frames over mpirun (docs/clusters.md): the image of
`mpirun -np N refsplat render --bricks K` is byte-identical for N = 1 to 4
and to `refsplat render --bricks K` in one process, whether each rank reads
only its bricks' windows (the default: NetCDF subarrays for a file) or the
whole volume (--whole-volume); a rank that cannot read its scene stops every
rank with one message, no image and no hang.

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
    whole = os.path.join(work, f"{example}-{k}-whole.png")
    r = run([*MPIRUN, "-np", "2", REFSPLAT, "render", "--example", example, "--bricks", str(k), "--threads", "1",
             "--whole-volume", "-o", whole])
    same = r.returncode == 0 and open(whole, "rb").read() == open(one, "rb").read()
    check(same, f"{example}, {k} bricks, np 2, every rank holding the whole volume: the same bytes as windows")

# A NetCDF file on a rectilinear pressure grid (positive down), read as
# subarrays by each rank: the same bytes as every rank reading it whole.
if shutil.which("ncgen"):
    nx, ny, nz = 21, 18, 13
    levels = [1000.0 - 60.0 * k - 1.5 * k * k for k in range(nz)]
    values = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                values.append(f"{((i - 10) ** 2 + (j - 9) ** 2) / 200.0 + 0.05 * k:.4f}")
    # A wind whose vertical component is in other units: the readers of
    # the windows notice it, and rank 0 says it once.
    wind = "".join(f"float {n}(level, lat, lon) ; {n}:standard_name = \"{sn}\" ; {n}:units = \"{u}\" ; "
                   for n, sn, u in (("u", "eastward_wind", "m s-1"), ("v", "northward_wind", "m s-1"),
                                    ("w", "upward_air_velocity", "Pa s-1")))
    cdl = ("netcdf p { dimensions: level = %d ; lat = %d ; lon = %d ; variables: "
           "float level(level) ; level:units = \"hPa\" ; level:positive = \"down\" ; "
           "float lat(lat) ; float lon(lon) ; float t(level, lat, lon) ; t:units = \"K\" ; %s"
           "data: level = %s ; lat = %s ; lon = %s ; t = %s ; u = %s ; v = %s ; w = %s ; }" % (
               nz, ny, nx, wind, ", ".join(f"{v:.1f}" for v in levels), ", ".join(str(30 + 2 * j) for j in range(ny)),
               ", ".join(str(100 + 2 * i) for i in range(nx)), *([", ".join(values)] * 4)))
    with open(os.path.join(work, "p.cdl"), "w") as f:
        f.write(cdl)
    nc = os.path.join(work, "p.nc")
    subprocess.run(["ncgen", "-o", nc, os.path.join(work, "p.cdl")], check=True)
    scene = os.path.join(work, "p.json")
    with open(scene, "w") as f:
        f.write('{"data": {"file": "p.nc", "vertical": "log"}, "scalar": "t", '
                '"camera": {"projection": "perspective"}, "image": {"width": 160, "height": 120}}')
    ref = os.path.join(work, "p-whole.png")
    r = run([REFSPLAT, "render", scene, "--bricks", "64", "--whole-volume", "-o", ref])
    check(r.returncode == 0, f"NetCDF, whole volume: exit {r.returncode} {r.stderr.strip()[-300:]}")
    for n in (1, 3):
        out = os.path.join(work, f"p-np{n}.png")
        r = run([*MPIRUN, "-np", str(n), REFSPLAT, "render", scene, "--bricks", "64", "-o", out])
        read = sum(int(x) for x in re.findall(r"(\d+) nodes read", r.stdout))
        same = r.returncode == 0 and open(out, "rb").read() == open(ref, "rb").read()
        check(same and 0 < read < 2 * nx * ny * nz,
              f"NetCDF subarrays, 64 bricks, np {n}: {read} nodes read in all, the same bytes as the whole volume "
              f"{r.stderr.strip()[-300:]}")
        warned = [line for line in r.stderr.splitlines() if line.startswith("refsplat: warning:")]
        check(len(warned) == 1 and "different units" in warned[0],
              f"NetCDF subarrays, np {n}: the reader's warning once: {warned}")

# A scene with an isosurface falls back to the whole volume, and says so.
iso = os.path.join(work, "iso.json")
with open(iso, "w") as f:
    f.write('{"opaque": {"isosurface": {"field": "magnitude", "value": 0.2}}, "image": {"width": 64, "height": 64}}')
r = run([REFSPLAT, "render", iso, "--bricks", "8", "-o", os.path.join(work, "iso.png")])
check(r.returncode == 0 and "the isosurface needs the whole volume" in r.stderr,
      f"an isosurface scene: exit {r.returncode}, {r.stderr.strip()[-200:]}")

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
