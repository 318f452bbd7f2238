#!/usr/bin/env python3
"""Interruption (docs/reliability.md): SIGINT and SIGTERM during render,
animate and gallery stop the program within a second with exit 130 or 143,
leave no partial or temporary file, and every file that is there is
byte-identical to the one an uninterrupted run writes. The moments are a
fixed list, so every machine tries the same ones.

Usage: interrupt_test.py REFSPLAT
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

REFSPLAT = os.path.abspath(sys.argv[1])
work = tempfile.mkdtemp(prefix="refsplat-int-")

jobs = {
    # A render long enough to be interrupted in every stage: 1024^2 line bundles.
    "render": lambda d: ["render", "--example", "tornado-line-bundles", "-o", os.path.join(d, "x.png"), "-q",
                         "--threads", "2"],
    "animate": lambda d: ["animate", "--example", "tornado-vands", "--frames", "12", "-o", os.path.join(d, "f_%02d.png"),
                          "-q", "--threads", "1", "--jobs", "2"],
    "gallery": lambda d: ["gallery", "textured-splats", "-o", d, "--panel-size", "64", "--threads", "2"],
}


def run_to_end(name):
    d = os.path.join(work, name + "-reference")
    os.makedirs(d)
    t0 = time.monotonic()
    subprocess.run([REFSPLAT, *jobs[name](d)], check=True, stdout=subprocess.DEVNULL)
    return d, time.monotonic() - t0


def files(d):
    return {f: open(os.path.join(d, f), "rb").read() for f in sorted(os.listdir(d))}


failures = []
tried = 0
for name in jobs:
    ref_dir, seconds = run_to_end(name)
    reference = files(ref_dir)
    # Moments spread over the run, and two in its first tenth of a second.
    moments = [0.05, 0.1] + [seconds * f for f in (0.2, 0.45, 0.7, 0.9)]
    for i, at in enumerate(moments):
        sig = signal.SIGINT if i % 2 == 0 else signal.SIGTERM
        d = os.path.join(work, f"{name}-{i}")
        os.makedirs(d)
        p = subprocess.Popen([REFSPLAT, *jobs[name](d)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(at)
        sent = time.monotonic()
        p.send_signal(sig)
        try:
            _, err = p.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            p.kill()
            failures.append(f"{name} at {at:.2f} s ({sig.name}): still running 10 s after the signal")
            continue
        took = time.monotonic() - sent
        tried += 1
        got = files(d)
        problems = []
        if p.returncode == 0:
            pass  # finished before the signal came: then everything must be there
        elif p.returncode == -sig.value and at < 0.2 and not got:
            pass  # the signal came before main set its handler (a slow start, as under TSan): nothing was begun
        elif p.returncode != 128 + sig.value:
            problems.append(f"exit {p.returncode}, expected {128 + sig.value}")
        if took > 1.0:
            problems.append(f"took {took:.2f} s to stop")
        for f, data in got.items():
            if f.endswith("_manifest.jsonl") and f in reference:
                # A frame job's manifest names the frames finished so far:
                # its lines are the uninterrupted run's, fewer, in any order.
                lines, full = data.splitlines(), reference[f].splitlines()
                if not lines or lines[0] != full[0] or not set(lines[1:]) <= set(full[1:]):
                    problems.append(f"{f} is not part of the uninterrupted run's manifest")
                elif [x for x in lines[1:] if json.loads(x)["file"] not in got]:
                    problems.append(f"{f} names a frame that is not there")
                continue
            if f not in reference:
                problems.append(f"left {f} (not an output of the command: a temporary?)")
            elif data != reference[f]:
                problems.append(f"{f} differs from the uninterrupted run's (a partial file)")
        if p.returncode == 0 and set(got) != set(reference):
            problems.append("exited 0 without writing every output")
        status = "ok  " if not problems else "FAIL"
        print(f"{status} {name} {sig.name} at {at:.2f} s of {seconds:.2f}: exit {p.returncode} after {took * 1000:.0f} ms, "
              f"{len(got)} of {len(reference)} files kept")
        if problems:
            failures.append(f"{name} at {at:.2f} s ({sig.name}): " + "; ".join(problems) + f"; stderr: {err.strip()[-200:]}")

shutil.rmtree(work, ignore_errors=True)
print(f"{tried - len(failures)} of {tried} interruptions clean")
if failures:
    print("\n".join(failures))
    sys.exit(1)
