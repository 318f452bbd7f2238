#!/usr/bin/env python3
"""Frame-parallel jobs (docs/clusters.md): the frames of a job split into
shards (--shard K/N) or spread over mpirun's ranks are byte-identical to one
process's; a job killed with SIGKILL at moments drawn from a fixed seed and
resumed (--resume) ends with the same bytes and no temporaries; --resume
draws again exactly the frames that are missing or changed.

Usage: frame_jobs_test.py REFSPLAT WITH_MPI(0|1)
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REFSPLAT = os.path.abspath(sys.argv[1])
WITH_MPI = sys.argv[2] in ("1", "ON", "TRUE", "YES")
work = tempfile.mkdtemp(prefix="refsplat-frames-")
FRAMES = 10
failures = []


def job(d, *extra):
    return [REFSPLAT, "animate", "--example", "tornado-vands", "--frames", str(FRAMES), "-o",
            os.path.join(d, "v_%02d.png"), "-q", "--threads", "1", *extra]


def frames(d):
    return {f: open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d)) if f.endswith(".png")}


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, **kw)


ref = os.path.join(work, "one")
os.makedirs(ref)
t0 = time.monotonic()
r = run(job(ref, "--jobs", "2"))
seconds = time.monotonic() - t0
check(r.returncode == 0, f"one process: exit {r.returncode} {r.stderr.strip()}")
reference = frames(ref)
check(len(reference) == FRAMES, f"one process wrote {len(reference)} frames")
check(len(set(reference.values())) == FRAMES, "the loop's frames differ from each other (a test that can fail)")

# Shards: 3 processes, one per shard, into one folder.
sh = os.path.join(work, "shards")
os.makedirs(sh)
for k in range(3):
    r = run(job(sh, "--shard", f"{k}/3"))
    check(r.returncode == 0, f"shard {k}/3: exit {r.returncode} {r.stderr.strip()}")
    mine = [f for f in range(FRAMES) if f % 3 == k]
    check(f"{len(mine)} frames (shard {k} of 3)" in r.stdout, f"shard {k}/3 drew frames {mine}: {r.stdout.splitlines()[-1:]}")
check(frames(sh) == reference, "3 shards' frames are byte-identical to one process's")
check(sorted(f for f in os.listdir(sh) if f.endswith(".jsonl")) == [f"v_manifest.{k}-of-3.jsonl" for k in range(3)],
      "one manifest per shard")

# Bad shards: refused before any work, nothing written.
for bad in ["3/3", "-1/2", "1", "a/b", "0/0", "1/2/3"]:
    d = os.path.join(work, "bad")
    os.makedirs(d, exist_ok=True)
    r = run(job(d, "--shard", bad))
    check(r.returncode == 1 and "--shard" in r.stderr and not os.listdir(d), f"--shard {bad}: exit {r.returncode}, "
          f"{r.stderr.strip()}")
r = run(job(os.path.join(work, "bad"), "--shard", "0/2", "--gif", os.path.join(work, "bad", "x.gif")))
check(r.returncode == 1 and "--gif" in r.stderr, f"--gif with shards refused: {r.stderr.strip()}")

# --resume draws exactly what is missing or changed.
shutil.copytree(sh, os.path.join(work, "resume"))
rd = os.path.join(work, "resume")
os.remove(os.path.join(rd, "v_03.png"))
with open(os.path.join(rd, "v_07.png"), "ab") as f:
    f.write(b"x")
r = run(job(rd, "--resume"))
drawn = sorted(line.split(":")[0] for line in r.stdout.splitlines() if line.endswith(")") is False and "hash" in line)
check(r.returncode == 0 and drawn == [os.path.join(rd, "v_03.png"), os.path.join(rd, "v_07.png")],
      f"--resume after removing frame 3 and changing frame 7 drew {[os.path.basename(x) for x in drawn]}")
check(frames(rd) == reference, "resumed frames are byte-identical")
r = run(job(rd, "--resume", "--path", "reference"))
check(r.returncode == 0 and f"{FRAMES} kept" in r.stdout, "a second --resume keeps every frame: " + (r.stdout.splitlines() or [""])[-1])
r = run(job(rd, "--resume", "--alpha"))
check(r.returncode == 0 and "kept" not in r.stdout and "other parameters" in r.stderr,
      "--resume with other parameters (--alpha) draws every frame again")

# SIGKILL at seeded moments, resumed each time: the same bytes in the end.
rng = random.Random(15)
kd = os.path.join(work, "killed")
os.makedirs(kd)
kills = 0
for i in range(5):
    p = subprocess.Popen(job(kd, "--resume", "--jobs", "2"), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(rng.uniform(0.05, 0.5) * seconds)
    if p.poll() is None:
        p.send_signal(signal.SIGKILL)
        kills += 1
    p.wait()
left = sorted(os.listdir(kd))
r = run(job(kd, "--resume", "--jobs", "2"))
check(r.returncode == 0, f"resume after {kills} kills: exit {r.returncode} {r.stderr.strip()}")
check(frames(kd) == reference, f"after {kills} SIGKILLs and resumes the frames are byte-identical ({len(left)} files "
      "were there before the last run)")
check(not [f for f in os.listdir(kd) if f.startswith(".")], "no temporaries are left: " + " ".join(os.listdir(kd)))

# A time series in shards: one frame per step.
if shutil.which("ncgen"):
    td = os.path.join(work, "series")
    os.makedirs(td)
    n, steps = 10, 5
    values = [f"{((x * 7 + y * 3 + z * 5 + 4 * t) % 23) / 23:.4f}" for t in range(steps) for z in range(n) for y in range(n)
              for x in range(n)]
    cdl = (f"netcdf s {{ dimensions: time = {steps} ; z = {n} ; y = {n} ; x = {n} ; variables: double time(time) ; "
           'time:units = "hours since 2000-01-01" ; float t(time, z, y, x) ; '
           f"data: time = {', '.join(str(i) for i in range(steps))} ; t = {', '.join(values)} ; }}")
    with open(os.path.join(td, "s.cdl"), "w") as f:
        f.write(cdl)
    subprocess.run(["ncgen", "-o", os.path.join(td, "s.nc"), os.path.join(td, "s.cdl")], check=True)
    with open(os.path.join(td, "s.json"), "w") as f:
        f.write('{"data": {"file": "s.nc"}, "scalar": "t", "image": {"width": 96, "height": 96}}')
    def series(d, *extra):
        return [REFSPLAT, "animate", os.path.join(td, "s.json"), "--time-series", "-o", os.path.join(d, "s_%02d.png"),
                "-q", "--threads", "1", *extra]
    one, split = os.path.join(td, "one"), os.path.join(td, "split")
    os.makedirs(one)
    os.makedirs(split)
    r = run(series(one))
    check(r.returncode == 0 and len(frames(one)) == steps, f"time series, one process: {len(frames(one))} frames "
          f"{r.stderr.strip()[-200:]}")
    for k in range(2):
        r = run(series(split, "--shard", f"{k}/2"))
        check(r.returncode == 0, f"time series, shard {k}/2: exit {r.returncode} {r.stderr.strip()[-200:]}")
    check(frames(split) == frames(one) and len(set(frames(one).values())) == steps,
          "time series: 2 shards' frames are byte-identical to one process's (and differ step to step)")

# The gallery's sheets in shards.
gd = os.path.join(work, "gallery")
for k in range(3):
    r = run([REFSPLAT, "gallery", "hair-splats", "-o", os.path.join(gd, "split"), "--panel-size", "48", "--threads", "1",
             "--shard", f"{k}/3"])
    check(r.returncode == 0 and len(r.stdout.split()) == 2, f"gallery shard {k}/3 wrote {r.stdout.split()}")
r = run([REFSPLAT, "gallery", "hair-splats", "-o", os.path.join(gd, "one"), "--panel-size", "48", "--threads", "1"])
check(frames(os.path.join(gd, "split")) == frames(os.path.join(gd, "one")) and len(frames(os.path.join(gd, "one"))) == 6,
      "gallery: 3 shards' sheets are byte-identical to one process's")

if WITH_MPI and shutil.which("mpirun"):
    for n in range(1, 5):
        d = os.path.join(work, f"mpi{n}")
        os.makedirs(d)
        r = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(n), *job(d)], timeout=300)
        check(r.returncode == 0, f"mpirun -np {n}: exit {r.returncode} {r.stderr.strip()[-300:]}")
        check(frames(d) == reference, f"mpirun -np {n}: frames byte-identical to one process's")
        hashes = [line for line in r.stdout.splitlines() if ": hash " in line]
        check(len(hashes) == FRAMES, f"mpirun -np {n}: rank 0 lists all {FRAMES} frames ({len(hashes)})")
    r = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", REFSPLAT, "gallery", "hair-splats", "-o",
             os.path.join(gd, "mpi"), "--panel-size", "48", "--threads", "1"], timeout=300)
    check(r.returncode == 0 and frames(os.path.join(gd, "mpi")) == frames(os.path.join(gd, "one")) and
          len(r.stdout.split()) == 6, "mpirun -np 2 gallery: rank 0 lists 6 sheets, byte-identical to one process's")
    d = os.path.join(work, "mpi-bad")
    os.makedirs(d)
    scene = os.path.join(d, "scene.json")
    with open(scene, "w") as f:
        f.write('{"data": {"file": "missing.nc"}}')
    r = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "3", REFSPLAT, "animate", scene, "-o",
             os.path.join(d, "v_%02d.png")], timeout=300)
    errors = [line for line in r.stderr.splitlines() if line.startswith("refsplat: error")]
    check(r.returncode != 0 and len(errors) == 1 and not [f for f in os.listdir(d) if f.endswith(".png")],
          f"mpirun with a missing data file: exit {r.returncode}, one message: {errors}")
    r = run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", *job(d, "--shard", "0/2")], timeout=300)
    check(r.returncode != 0 and "--shard" in r.stderr, "--shard under mpirun is refused")
else:
    print("skip: the MPI runs (refsplat built without MPI, or no mpirun)")

shutil.rmtree(work, ignore_errors=True)
if failures:
    print(f"{len(failures)} failed")
    sys.exit(1)
print("all passed")
