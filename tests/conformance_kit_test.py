#!/usr/bin/env python3
"""The conformance kit end to end (docs/conformance.md): the exported suite
replayed through Mesa (llvmpipe through EGL and through OSMesa, softpipe
through EGL) passes its own tolerances; a candidate set with one wrong
blend fails exactly that case, and the report names it, first; the report
page renders in headless Chromium with no console message, the failing
case at the top; a damaged suite, a wrong-sized image and another
version's manifest each give a message naming the case and a non-zero exit.

Usage: conformance_kit_test.py REFSPLAT
Exit 77 (skipped) where refsplat-gl or chromium is not there.
"""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import xml.etree.ElementTree
import zlib

REFSPLAT = os.path.abspath(sys.argv[1])
GL = os.path.join(os.path.dirname(REFSPLAT), "refsplat-gl")
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
work = tempfile.mkdtemp(prefix="refsplat-kit-")
suite = os.path.join(work, "suite")
failures = []


def run(*args, env=None, expect=0):
    p = subprocess.run([REFSPLAT, *args], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ, **(env or {})))
    if p.returncode != expect:
        failures.append(f"refsplat {' '.join(args)}: exit {p.returncode}, expected {expect}\n{p.stdout}{p.stderr}")
    return p


def check(cond, what):
    if not cond:
        failures.append(what)
    print(("ok   " if cond else "FAIL ") + what)


def results(folder):
    with open(os.path.join(folder, "results.json")) as f:
        return json.load(f)


if not os.access(GL, os.X_OK):
    print("skipped: refsplat-gl is not built (REFSPLAT_GL)")
    sys.exit(77)

run("suite", "export", suite, "--set", "all")
with open(os.path.join(suite, "manifest.json")) as f:
    manifest = json.load(f)
ids = [c["id"] for c in manifest["cases"]]
check(len(ids) > 70, f"the suite has {len(ids)} cases")

# 1. Mesa passes its own tolerances, through both kinds of context.
for driver, context in (("llvmpipe", "egl"), ("llvmpipe", "osmesa"), ("softpipe", "egl")):
    out = os.path.join(work, f"{driver}-{context}")
    p = run("suite", "run", suite, "--gl", "--context", context, "-o", out, env={"GALLIUM_DRIVER": driver})
    r = results(out)
    check(r["summary"]["passed"] == len(ids) and driver in r["renderer"] and f"({context})" in r["renderer"],
          f"{driver} through {context}: {r['summary']} ({r['renderer']})")
    # The manifest's measured numbers are this driver's worst case per
    # class, on the Mesa they were measured on: measured, not guessed.
    if "Mesa 22.3.6" in r["renderer"]:
        worst = {}
        for c in r["cases"]:
            w = worst.setdefault(c["tolerance"], [0, 0.0, 0.0])
            w[:] = [max(w[0], c["max_lsb"]), max(w[1], c["over1_percent"]), max(w[2], c["over3_percent"])]
        off = []
        for name, w in worst.items():
            rec = manifest["tolerance_classes"][name]["measured"][driver]
            if (rec["max_lsb"], round(rec["over1_percent"], 3), round(rec["over3_percent"], 3)) != \
                    (w[0], round(w[1], 3), round(w[2], 3)):
                off.append(f"{name}: recorded {rec}, measured {w}")
        check(not off, f"{driver}: the manifest's numbers are what this run measured {off}")
    else:
        print(f"note: not Mesa 22.3.6 ({r['renderer']}): the recorded numbers are not compared")

# 2. One wrong blend: blend-src-dst-color drawn with SRC_COLOR instead.
cand = os.path.join(work, "candidates")
os.makedirs(cand)
for i in ids:
    shutil.copy(os.path.join(suite, i + ".png"), cand)
shutil.copy(os.path.join(suite, "blend-src-src-color.png"), os.path.join(cand, "blend-src-dst-color.png"))
p = run("suite", "check", suite, "--images", cand, expect=2)
failed = [c["id"] for c in results(cand)["cases"] if c["verdict"] != "pass"]
check(failed == ["blend-src-dst-color"], f"only the wrong blend fails: {failed}")
check("FAIL blend-src-dst-color:" in p.stdout, "the summary on stdout names it")
junit = open(os.path.join(cand, "junit.xml")).read()
suites = xml.etree.ElementTree.fromstring(junit)  # well-formed, as a CI system reads it
check(suites.tag == "testsuites" and len(suites.findall("./testsuite/testcase")) == len(ids)
      and [t.get("name") for t in suites.iter("testcase") if t.find("failure") is not None] == ["blend-src-dst-color"],
      "junit.xml parses: a test case per suite case, the one failure")
check(junit.count("<failure") == 1 and 'name="blend-src-dst-color"><' in junit.replace(">\n", "><").replace("  ", ""),
      "junit.xml has one failure, that case's")

# 3. The report in headless Chromium: no console message, the failure first.
report = os.path.join(cand, "report.html")
if CHROMIUM is None:
    print("skipped: chromium is not installed (scripts/setup.sh installs it)")
    sys.exit(77 if not failures else 1)
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
         f"--user-data-dir={work}/chromium"]
shot = os.path.join(work, "report.png")
p = subprocess.run([CHROMIUM, *flags, "--window-size=1200,900", f"--screenshot={shot}", "file://" + report],
                   capture_output=True, text=True, timeout=120)
console = [l for l in p.stderr.splitlines() if "CONSOLE" in l]
check(os.path.exists(shot), "Chromium took a screenshot of the report")
check(not console, f"no console messages: {console}")
p = subprocess.run([CHROMIUM, *flags, "--dump-dom", "file://" + report], capture_output=True, text=True, timeout=120)
dom = p.stdout
first = dom.find('<section class="case ')
check(dom[first:first + 60].startswith('<section class="case fail" id="blend-src-dst-color"'),
      "the rendered page's first case is the failure: " + dom[first:first + 60])


def png_pixels(path):
    """RGB(A) 8-bit non-interlaced PNG -> (width, height, channels, rows)."""
    data = open(path, "rb").read()
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype = struct.unpack(">IIBB", body[:10])
            ch = {2: 3, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, rows, prev = zlib.decompress(idat), [], bytearray(w * ch)
    stride = w * ch
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b, c = prev[i], prev[i - ch] if i >= ch else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return w, h, ch, rows


# The badges' colours (report.cpp's style): the first badge on the page,
# top to bottom, is the failure's red, not the passes' green.
w, h, ch, rows = png_pixels(shot)
first_badge = None
for y in range(h):
    for x in range(0, w):
        px = tuple(rows[y][x * ch:x * ch + 3])
        if px in ((0xc0, 0, 0), (0x20, 0x80, 0x20)):
            first_badge = px
            break
    if first_badge:
        break
check(first_badge == (0xc0, 0, 0), f"the screenshot's first badge is red: {first_badge}")

# 4. Bad input: the message names the case, the exit is not 0.
def damaged(name, change, expect, words, images=None, command="check"):
    d = os.path.join(work, name)
    shutil.copytree(suite, d)
    change(d)
    args = ["suite", "check", d, "--images", images or cand] if command == "check" else ["suite", "run", d, "--gl"]
    p = run(*args, expect=expect)
    check(words in p.stderr + p.stdout, f"{name}: exit {p.returncode}, says '{words}'")


damaged("missing-file", lambda d: os.remove(os.path.join(d, "depth-less.rsdl")), 4,
        "case depth-less: depth-less.rsdl is missing")
def corrupt(d):
    with open(os.path.join(d, "points-size-3.png"), "r+b") as f:
        f.seek(60)
        b = f.read(1)
        f.seek(60)
        f.write(bytes([b[0] ^ 0x40]))
damaged("corrupted-file", corrupt, 4, "case points-size-3: points-size-3.png does not match the manifest's hash")
damaged("corrupted-file-run", corrupt, 4, "case points-size-3: points-size-3.png does not match", command="run")
def other_version(d):
    m = os.path.join(d, "manifest.json")
    text = open(m).read().replace('"refsplat_suite": 1', '"refsplat_suite": 2', 1)
    open(m, "w").write(text)
damaged("other-version", other_version, 4, "manifest.json is of suite version 2")
small = os.path.join(work, "small")
shutil.copytree(cand, small)
shutil.copy(os.path.join(suite, "alpha-test.png"), os.path.join(small, "blend-src-one.png"))  # 64x32, not 64x48
p = run("suite", "check", suite, "--images", small, expect=2)
check("FAIL blend-src-one: the image is 64x32, the case is 64x48" in p.stdout, "a wrongly sized image fails its case, saying so")
p = run("suite", "check", os.path.join(work, "nowhere"), "--images", cand, expect=4)
check("has no manifest.json" in p.stderr, "a folder that is no suite")

shutil.rmtree(work, ignore_errors=True)
if failures:
    print("\n".join(["", "FAILURES:"] + failures))
    sys.exit(1)
print("conformance kit: all checks passed")
