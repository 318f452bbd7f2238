#!/usr/bin/env python3
"""The bad-input catalogue (docs/reliability.md): every entry point of the
command line fed inputs nobody checked, each with the exit code and the
first words of the message it must give. For every case: the exit code is
the one in the table, stderr's first error line starts with the words in
the table, nothing crashes (no signal), nothing hangs (60 s), and the
output folder holds nothing afterwards (no partial file, no temporary).

Usage: bad_inputs_test.py REFSPLAT [--list]
"""
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import zlib

REFSPLAT = os.path.abspath(sys.argv[1])
LIST = "--list" in sys.argv
USAGE = 64  # sysexits' EX_USAGE: a bad command line
work = tempfile.mkdtemp(prefix="refsplat-bad-")
out = os.path.join(work, "out")  # every case writes only here
fx = os.path.join(work, "fixtures")
os.makedirs(fx)


def path(name):
    return os.path.join(fx, name)


def write(name, data):
    with open(path(name), "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)
    return path(name)


def scene(name, text):
    return write(name, text)


# ---- fixtures: valid files first, then what is wrong with them ----------

def vtk_binary(n=8, vectors=None, scalars=None):
    count = n * n * n
    head = (f"# vtk DataFile Version 3.0\nbad-input fixture\nBINARY\nDATASET STRUCTURED_POINTS\n"
            f"DIMENSIONS {n} {n} {n}\nORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA {count}\n").encode()
    s = scalars if scalars is not None else [float(i % 7) for i in range(count)]
    v = vectors if vectors is not None else [c for i in range(count) for c in (1.0, 0.5 * (i % 3), 0.25)]
    body = b"SCALARS s float 1\nLOOKUP_TABLE default\n" + struct.pack(f">{count}f", *s) + b"\n"
    body += b"VECTORS v float\n" + struct.pack(f">{3 * count}f", *v) + b"\n"
    return head + body


good_vtk = vtk_binary()
write("good.vtk", good_vtk)
n3 = 8 * 8 * 8
write("nan.vtk", vtk_binary(scalars=[float("nan") if i % 5 == 0 else 1.0 + i % 3 for i in range(n3)]))
write("inf.vtk", vtk_binary(scalars=[float("inf") if i % 9 == 0 else 1.0 for i in range(n3)]))
write("allnan.vtk", vtk_binary(scalars=[float("nan")] * n3))
write("zerovec.vtk", vtk_binary(vectors=[0.0] * (3 * n3)))
for cut in (10, 120, len(good_vtk) // 2, len(good_vtk) - 5):
    write(f"cut{cut}.vtk", good_vtk[:cut])
write("negdims.vtk", good_vtk.replace(b"DIMENSIONS 8 8 8", b"DIMENSIONS -8 8 8"))
write("zerodims.vtk", good_vtk.replace(b"DIMENSIONS 8 8 8", b"DIMENSIONS 0 8 8"))

nrrd_head = "NRRD0004\ntype: float\ndimension: 3\nsizes: {}\nencoding: raw\nendian: little\n\n"
write("good.nrrd", nrrd_head.format("4 4 4").encode() + struct.pack("<64f", *range(64)))
write("short.nrrd", nrrd_head.format("4 4 4").encode() + struct.pack("<40f", *range(40)))
write("huge.nrrd", nrrd_head.format("2147483648 1 1").encode() + b"\0" * 64)
write("bigcube.nrrd", nrrd_head.format("65536 65536 65536").encode() + b"\0" * 64)
write("neg.nrrd", nrrd_head.format("-4 4 4").encode() + b"\0" * 64)
write("zero.nrrd", nrrd_head.format("0 4 4").encode())

write("nodata.json", '{"data": "missing.raw", "dims": [4, 4, 4], "type": "float32", "components": 1}')
scene("nodata_scene.json", '{"data": {"file": "nodata.json"}}')

# NetCDF from CDL, when ncgen is there (scripts/setup.sh installs it).
have_ncgen = shutil.which("ncgen") is not None
if have_ncgen:
    cdl = ("netcdf g { dimensions: z = 4 ; y = 4 ; x = 4 ; variables: float t(z, y, x) ; t:_FillValue = -999.f ; "
           "data: t = " + ", ".join(str(i) for i in range(64)) + " ; }")
    write("good.cdl", cdl)
    subprocess.run(["ncgen", "-o", path("good.nc"), path("good.cdl")], check=True)
    nc = open(path("good.nc"), "rb").read()
    write("cut.nc", nc[: len(nc) - 40])
    write("cuthead.nc", nc[:30])
    write("missing.cdl", cdl.replace(", ".join(str(i) for i in range(64)), ", ".join(["-999"] * 64)))
    subprocess.run(["ncgen", "-o", path("allmissing.nc"), path("missing.cdl")], check=True)

# Scenes.
base = '"data": {"procedural": "tornado", "size": 12}, "image": {"width": 32, "height": 32}'
scene("ok.json", "{" + base + "}")
scene("notjson.json", "this is not a scene")
scene("empty.json", "")
scene("binary.json", bytes(range(256)).decode("latin-1"))
good_scene = open(path("ok.json")).read()
for cut in (1, 15, len(good_scene) - 2):
    scene(f"cut{cut}.json", good_scene[:cut])
scene("unknownkey.json", '{"data": {"procedural": "tornado"}, "splatt": {}}')
scene("width0.json", '{"image": {"width": 0, "height": 32}}')
scene("chunk_text.json", '{"drawlist_chunk_mb": "big"}')
scene("wide.json", '{"image": {"width": 100000, "height": 100000}}')
scene("big.json", '{"data": {"procedural": "tornado", "size": 4}, "image": {"width": 16384, "height": 16384}}')
scene("negsize.json", '{"splat": {"size": -1}}')
scene("size0.json", '{"data": {"procedural": "tornado", "size": 0}}')
scene("size2g.json", '{"data": {"procedural": "tornado", "size": 2147483648}}')
scene("bigvolume.json", '{"data": {"procedural": "tornado", "size": 1024}}')
scene("nan.json", '{"splat": {"size": NaN}}')
scene("overflow.json", '{"splat": {"size": 1e400}}')
scene("icons.json", '{"technique": "textured-splats", "textured": {"icons": {"resolution": 1024, '
                    '"foreshortening": 256, "phases": 256}}}')
scene("nofile.json", '{"data": {"file": "absent.nc"}}')
scene("allnan.json", '{"data": {"file": "allnan.vtk"}, "scalar": "s"}')
scene("nanfield.json", '{"data": {"file": "nan.vtk"}, "scalar": "s", "image": {"width": 32, "height": 32}}')
scene("inffield.json", '{"data": {"file": "inf.vtk"}, "scalar": "s", "image": {"width": 32, "height": 32}}')
scene("zerovec.json", '{"data": {"file": "zerovec.vtk"}, "scalar": "s", "technique": "line-bundles", '
                      '"image": {"width": 32, "height": 32}}')
scene("noise_nofield.json", '{"technique": "noise-splats", "noise": {"field": "absent"}}')

# DrawLists: a good one from refsplat itself, then damaged copies.
subprocess.run([REFSPLAT, "record", path("ok.json"), "-o", path("good.rsdl")], check=True,
               stdout=subprocess.DEVNULL)
rsdl = open(path("good.rsdl"), "rb").read()
for cut in (4, 71, 200, len(rsdl) - 1):
    write(f"cut{cut}.rsdl", rsdl[:cut])
write("magic.rsdl", b"XSDL" + rsdl[4:])
write("version.rsdl", rsdl[:8] + struct.pack("<I", 99) + rsdl[12:])
write("prims.rsdl", rsdl[:48] + struct.pack("<Q", 1 << 40) + rsdl[56:])
write("states.rsdl", rsdl[:24] + struct.pack("<Q", 1 << 40) + rsdl[32:])
flipped = bytearray(rsdl)
flipped[len(rsdl) // 2] ^= 0x55
write("flipped.rsdl", bytes(flipped))


def png(width, height):
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    rows = zlib.compress(b"".join(b"\0" + b"\x80" * (3 * min(width, 64)) for _ in range(min(height, 4))))
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", rows) + chunk(b"IEND", b"")


subprocess.run([REFSPLAT, "demo", "--size", "32", "-o", path("a.png"), "-q"], check=True, stdout=subprocess.DEVNULL)
subprocess.run([REFSPLAT, "demo", "--size", "48", "-o", path("b48.png"), "-q"], check=True, stdout=subprocess.DEVNULL)
a_png = open(path("a.png"), "rb").read()
write("cut.png", a_png[: len(a_png) // 2])
write("huge.png", png(100000, 100000))
write("big.png", png(65536, 65536))
write("text.png", "not an image at all\n")

ro = os.path.join(work, "readonly")
os.makedirs(ro)
os.chmod(ro, 0o555)
as_nobody = os.geteuid() == 0  # root writes anywhere: run that case as nobody
os.chmod(work, 0o755)

O = lambda name: os.path.join(out, name)  # an output inside the checked folder
EX = ["--example", "tornado"]

# A frame job's folder with a manifest that is not one.
os.makedirs(path("jobs"), exist_ok=True)
write("jobs/fmanifest.jsonl", b"not json\n")

# ---- the catalogue: (id, argv, expected exit, first words, options) -------
# The first words are matched against the first line of stderr that says
# "refsplat: error:" (with that prefix removed), or, for usage errors,
# CLI11's first line.
cases = [
    # volume files, through info and render
    ("vtk-cut-10", ["info", path("cut10.vtk")], 1, path("cut10.vtk") + ":"),
    ("vtk-cut-120", ["info", path("cut120.vtk")], 1, path("cut120.vtk") + ":"),
    ("vtk-cut-half", ["info", path(f"cut{len(good_vtk) // 2}.vtk")], 1, path(f"cut{len(good_vtk) // 2}.vtk") + ":"),
    ("vtk-cut-end", ["info", path(f"cut{len(good_vtk) - 5}.vtk")], 1, path(f"cut{len(good_vtk) - 5}.vtk") + ":"),
    ("vtk-negative-dims", ["info", path("negdims.vtk")], 1, path("negdims.vtk") + ":"),
    ("vtk-zero-dims", ["info", path("zerodims.vtk")], 1, path("zerodims.vtk") + ":"),
    ("nrrd-short-data", ["info", path("short.nrrd")], 1, path("short.nrrd") + ":"),
    ("nrrd-2^31-points", ["info", path("huge.nrrd")], 1, path("huge.nrrd") + ":"),
    ("nrrd-65536^3", ["info", path("bigcube.nrrd")], 1, path("bigcube.nrrd") + ":"),
    ("nrrd-negative-size", ["info", path("neg.nrrd")], 1, path("neg.nrrd") + ":"),
    ("nrrd-zero-size", ["info", path("zero.nrrd")], 1, path("zero.nrrd") + ":"),
    ("raw-missing-data", ["render", path("nodata_scene.json"), "-o", O("x.png")], 1, path("nodata.json") + ":"),
    ("nan-data-renders", ["render", path("nanfield.json"), "-o", O("n.png")], 0, None, {"keep": ["n.png"]}),
    ("inf-data-renders", ["render", path("inffield.json"), "-o", O("i.png")], 0, None, {"keep": ["i.png"]}),
    ("all-missing-field", ["render", path("allnan.json"), "-o", O("m.png")], 1, "'s' has no values"),
    ("zero-vectors-everywhere", ["render", path("zerovec.json"), "-o", O("z.png")], 0, None, {"keep": ["z.png"]}),
    # scene files
    ("scene-not-json", ["render", path("notjson.json"), "-o", O("x.png")], 1, path("notjson.json") + ": scene: not valid JSON"),
    ("scene-empty", ["render", path("empty.json"), "-o", O("x.png")], 1, path("empty.json") + ": scene: not valid JSON"),
    ("scene-binary", ["render", path("binary.json"), "-o", O("x.png")], 1, path("binary.json") + ": scene: not valid JSON"),
    ("scene-cut-1", ["render", path("cut1.json"), "-o", O("x.png")], 1, path("cut1.json") + ": scene: not valid JSON"),
    ("scene-cut-15", ["render", path("cut15.json"), "-o", O("x.png")], 1, path("cut15.json") + ": scene: not valid JSON"),
    ("scene-cut-end", ["render", path(f"cut{len(good_scene) - 2}.json"), "-o", O("x.png")], 1,
     path(f"cut{len(good_scene) - 2}.json") + ": scene: not valid JSON"),
    ("scene-unknown-key", ["render", path("unknownkey.json"), "-o", O("x.png")], 1, path("unknownkey.json") + ': scene.splatt: unknown key (did you mean "splat"?)'),
    ("scene-drawlist-chunk-text", ["render", path("chunk_text.json"), "-o", O("x.png")], 1,
     path("chunk_text.json") + ": scene.drawlist_chunk_mb"),
    ("scene-width-0", ["render", path("width0.json"), "-o", O("x.png")], 1, path("width0.json") + ": scene.image.width"),
    ("scene-image-100000^2", ["render", path("wide.json"), "-o", O("x.png")], 1, path("wide.json") + ": scene.image.width"),
    ("scene-image-over-memory-limit", ["--memory-limit", "1G", "render", path("big.json"), "-o", O("x.png")], 1,
     "a 16384x16384 framebuffer needs 5.0 GiB, over the memory limit of 1.0 GiB"),
    ("scene-negative-splat-size", ["render", path("negsize.json"), "-o", O("x.png")], 1, path("negsize.json") + ": scene.splat.size"),
    ("scene-data-size-0", ["render", path("size0.json"), "-o", O("x.png")], 1, path("size0.json") + ": scene.data.size"),
    ("scene-data-size-2^31", ["render", path("size2g.json"), "-o", O("x.png")], 1, path("size2g.json") + ": scene.data.size"),
    ("scene-volume-over-memory-limit", ["--memory-limit", "4G", "render", path("bigvolume.json"), "-o", O("x.png")], 1,
     "a procedural tornado volume of 1024^3 points needs 24.0 GiB, over the memory limit of 4.0 GiB"),
    ("scene-nan-literal", ["render", path("nan.json"), "-o", O("x.png")], 1, path("nan.json") + ": scene: not valid JSON"),
    ("scene-number-overflow", ["render", path("overflow.json"), "-o", O("x.png")], 1, path("overflow.json") + ": scene: not valid JSON"),
    ("scene-icon-table-too-large", ["render", path("icons.json"), "-o", O("x.png")], 1, "an icon table of 256 x 256 textures of 1024^2 texels needs 2.0 TiB, over the memory limit"),
    ("scene-missing-data-file", ["render", path("nofile.json"), "-o", O("x.png")], 1, path("absent.nc") + ": no such file"),
    ("scene-is-a-directory", ["render", fx, "-o", O("x.png")], USAGE, "scene: File is actually a directory"),
    ("scene-missing-noise-field", ["render", path("noise_nofield.json"), "-o", O("x.png")], 1, "noise.field: no field 'absent'"),
    # DrawLists
    ("rsdl-cut-4", ["replay", path("cut4.rsdl"), "-o", O("x.png")], 1, path("cut4.rsdl") + ":"),
    ("rsdl-cut-71", ["replay", path("cut71.rsdl"), "-o", O("x.png")], 1, path("cut71.rsdl") + ":"),
    ("rsdl-cut-200", ["replay", path("cut200.rsdl"), "-o", O("x.png")], 1, path("cut200.rsdl") + ":"),
    ("rsdl-cut-last-byte", ["replay", path(f"cut{len(rsdl) - 1}.rsdl"), "-o", O("x.png")], 1,
     path(f"cut{len(rsdl) - 1}.rsdl") + ":"),
    ("rsdl-bad-magic", ["replay", path("magic.rsdl"), "-o", O("x.png")], 1, path("magic.rsdl") + ": DrawList file: not a refsplat DrawList file (bad magic)"),
    ("rsdl-version-99", ["replay", path("version.rsdl"), "-o", O("x.png")], 1, path("version.rsdl") + ":"),
    ("rsdl-2^40-vertices", ["replay", path("prims.rsdl"), "-o", O("x.png")], 1, path("prims.rsdl") + ":"),
    ("rsdl-2^40-states", ["replay", path("states.rsdl"), "-o", O("x.png")], 1, path("states.rsdl") + ":"),
    ("rsdl-flipped-byte", ["replay", path("flipped.rsdl"), "-o", O("x.png")], 1, path("flipped.rsdl") + ":"),
    # images (diff: 3 sizes differ, 4 unreadable)
    ("diff-missing-image", ["diff", path("a.png"), path("absent.png")], 4, "cannot read " + path("absent.png")),
    ("diff-cut-png", ["diff", path("a.png"), path("cut.png")], 4, "cannot read " + path("cut.png")),
    ("diff-text-as-png", ["diff", path("a.png"), path("text.png")], 4, "cannot read " + path("text.png")),
    ("diff-png-100000^2", ["diff", path("a.png"), path("huge.png")], 4, "cannot read " + path("huge.png")),
    ("diff-png-over-memory-limit", ["--memory-limit", "1G", "diff", path("a.png"), path("big.png")], 4,
     "reading " + path("big.png") + " (65536x65536, 3 channels) needs 60.0 GiB, over the memory limit"),
    ("diff-sizes-differ", ["diff", path("a.png"), path("b48.png")], 3, None),
    ("diff-heatmap-missing-dir", ["diff", path("a.png"), path("a.png"), "--heatmap", O("no/h.png")], 4,
     "cannot write " + O("no/h.png")),
    # command lines
    ("flag-unknown-subcommand", ["paint"], USAGE, "unknown command 'paint' (the commands: render, record, info"),
    ("flag-no-subcommand", [], USAGE, "A subcommand is required"),
    ("flag-threads-negative", ["render", *EX, "-o", O("x.png"), "--threads", "-1"], USAGE, "--threads: Value -1 not in range"),
    ("flag-drawlist-chunk-negative", ["render", *EX, "-o", O("x.png"), "--drawlist-chunk-mb", "-1"], USAGE,
     "--drawlist-chunk-mb: Value -1 not in range"),
    ("flag-tile-3", ["render", *EX, "-o", O("x.png"), "--tile", "3"], USAGE, "--tile: Value 3 not in range"),
    ("flag-frames-0", ["animate", *EX, "--frames", "0", "-o", O("f%d.png")], USAGE, "--frames: Value 0 not in range"),
    ("flag-path-unknown", ["render", *EX, "-o", O("x.png"), "--path", "fast"], USAGE, "--path: fast not in {reference,scalar,simd,wide}"),
    ("flag-memory-limit-bad", ["--memory-limit", "lots", "render", *EX, "-o", O("x.png")], USAGE,
     "--memory-limit: 'lots' is not a size"),
    ("flag-render-no-output", ["render", *EX], USAGE, "--output is required"),
    ("flag-file-and-example", ["render", path("ok.json"), *EX, "-o", O("x.png")], 1, "give either a scene file or --example"),
    ("flag-neither-file-nor-example", ["render", "-o", O("x.png")], 1, "give either a scene file or --example"),
    ("flag-gallery-unknown", ["gallery", "oil-paint", "-o", out], USAGE, "technique: oil-paint not in"),
    ("flag-demo-size-huge", ["demo", "--size", "100000", "-o", O("x.png")], USAGE, "--size: Value 100000 not in range"),
    ("env-memory-limit-bad", ["render", *EX, "-o", O("x.png")], 1, "REFSPLAT_MEMORY_LIMIT is 'many'",
     {"env": {"REFSPLAT_MEMORY_LIMIT": "many"}}),
    # outputs
    ("out-missing-dir", ["render", *EX, "-o", O("no/x.png")], 1, "cannot write " + O("no/x.png") + ": directory"),
    ("out-record-missing-dir", ["record", *EX, "-o", O("no/x.rsdl")], 1, "cannot write " + O("no/x.rsdl")),
    ("out-gif-missing-dir", ["animate", *EX, "--frames", "2", "-o", O("f%02d.png"), "--gif", O("no/a.gif")], 1,
     "cannot write " + O("no/a.gif")),
    ("out-is-a-directory", ["render", *EX, "-o", out], 1, "cannot write " + out),
    ("out-unknown-extension", ["render", *EX, "-o", O("x.xyz")], 1, "cannot write " + O("x.xyz")),
    ("out-read-only-dir", ["render", *EX, "-o", os.path.join(ro, "x.png")], 1,
     "cannot write " + os.path.join(ro, "x.png"), {"nobody": as_nobody, "dir": ro}),
    ("out-disk-full-ulimit", ["render", *EX, "-o", O("x.png")], 1, "cannot write " + O("x.png"), {"fsize": 16}),
    ("out-disk-full-exr-ulimit", ["render", *EX, "-o", O("x.exr")], 1, "cannot write " + O("x.exr"), {"fsize": 64}),
    ("out-animate-disk-full", ["animate", *EX, "--frames", "2", "-o", O("f%02d.png")], 1, "cannot write " + O("f00.png"),
     {"fsize": 16}),
    ("out-disk-full-tmpfs", ["render", *EX, "-o", "TMPFS/x.png"], 1, "cannot write TMPFS/x.png", {"tmpfs": True}),
    # bricks and frame jobs (docs/clusters.md)
    ("bricks-not-power-of-eight", ["render", *EX, "--bricks", "7", "-o", O("x.png")], 1,
     "bricks: 7 is not a power of eight"),
    ("bricks-too-deep", ["render", *EX, "--bricks", "2097152", "-o", O("x.png")], 1,
     "bricks: 2097152 bricks need an octree 7 levels deep; this grid's has 6"),
    ("bricks-zero", ["render", *EX, "--bricks", "0", "-o", O("x.png")], USAGE, "--bricks: Value 0 not in range"),
    ("bricks-whole-volume-alone", ["render", *EX, "--whole-volume", "-o", O("x.png")], USAGE,
     "--whole-volume requires --bricks"),
    # a rank's bricks read from a file cut short, and from a missing data file
    ("bricks-window-vtk-cut", ["render", scene("cut_vtk.json", '{"data": {"file": "cut%d.vtk"}, "scalar": "s"}' %
                                               (len(good_vtk) - 5)), "--bricks", "8", "-o", O("x.png")], 1,
     path(f"cut{len(good_vtk) - 5}.vtk") + ": truncated binary data"),
    ("bricks-window-nrrd-short", ["render", scene("short_nrrd.json", '{"data": {"file": "short.nrrd"}, "scalar": "data"}'),
                                  "--bricks", "8", "-o", O("x.png")], 1, path("short.nrrd") + ": truncated"),
    ("bricks-window-raw-missing", ["render", path("nodata_scene.json"), "--bricks", "8", "-o", O("x.png")], 1,
     path("nodata.json") + ": cannot open"),
    ("bricks-disk-full-ulimit", ["render", *EX, "--bricks", "8", "-o", O("x.png")], 1, "cannot write " + O("x.png"),
     {"fsize": 16}),
    ("animate-shard-out-of-range", ["animate", *EX, "--frames", "2", "--shard", "2/2", "-o", O("f%02d.png")], 1,
     "--shard '2/2': K counts from 0"),
    ("animate-shard-not-k-of-n", ["animate", *EX, "--frames", "2", "--shard", "half", "-o", O("f%02d.png")], 1,
     "--shard 'half': expected K/N"),
    ("animate-resume-bad-manifest", ["animate", *EX, "--frames", "2", "--resume", "-o", path("jobs/f%02d.png")], 1,
     path("jobs/fmanifest.jsonl") + ": not a refsplat frame manifest"),
    # the conformance kit (suite run and check: 4 for a damaged suite)
    ("suite-no-action", ["suite"], USAGE, "A subcommand is required"),
    ("suite-set-unknown", ["suite", "export", O("kit"), "--set", "most"], USAGE, "--set: most not in {core,techniques,all}"),
    ("suite-run-without-gl", ["suite", "run", fx], USAGE, "--gl is required"),
    ("suite-check-not-a-suite", ["suite", "check", fx, "--images", fx], 4, fx + " is not a suite: it has no manifest.json"),
    ("suite-check-report-missing-dir", ["suite", "check", fx, "--images", fx, "-o", O("no")], 4,
     "cannot write " + O("no/report.html") + ": directory"),
    ("suite-export-read-only-dir", ["suite", "export", os.path.join(ro, "kit")], 1,
     "cannot make the suite folder " + os.path.join(ro, "kit"), {"nobody": as_nobody, "dir": ro}),
    ("suite-export-disk-full-ulimit", ["suite", "export", O("kit"), "--set", "core"], 1, "cannot write " + O("kit/"),
     {"fsize": 16}),
    ("suite-export-disk-full-tmpfs", ["suite", "export", "TMPFS/kit", "--set", "core"], 1, "cannot write TMPFS/kit/",
     {"tmpfs": True}),
]
if have_ncgen:
    cases += [
        ("netcdf-cut-end", ["info", path("cut.nc")], 1, path("cut.nc") + ":"),
        ("netcdf-cut-header", ["info", path("cuthead.nc")], 1, path("cuthead.nc") + ":"),
        ("bricks-window-netcdf-cut", ["render", scene("cut_nc.json", '{"data": {"file": "cut.nc"}, "scalar": "t"}'),
                                      "--bricks", "8", "-o", O("x.png")], 1, path("cut.nc") + ":"),
        ("netcdf-all-missing", ["render", scene("allmissing_nc.json", '{"data": {"file": "allmissing.nc"}, "scalar": "t"}'),
                                "-o", O("x.png")], 1, "'t' has no values"),
    ]

if LIST:
    for c in cases:
        print(c[0])
    sys.exit(0)


def first_error_line(stderr, usage):
    lines = [l for l in stderr.splitlines() if l.strip()]
    for l in lines:
        if l.startswith("refsplat: error: "):
            return l[len("refsplat: error: "):]
    return lines[0] if lines else ""


failures = []
skipped = []
for case in cases:
    cid, argv, want_code, words = case[:4]
    opt = case[4] if len(case) > 4 else {}
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    os.chmod(out, 0o777)
    env = dict(os.environ)
    env.pop("REFSPLAT_MEMORY_LIMIT", None)  # the machine's default, unless the case sets one
    env.update(opt.get("env", {}))
    mount = None
    if opt.get("tmpfs"):
        mount = os.path.join(work, "tmpfs")
        os.makedirs(mount, exist_ok=True)
        if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=16k", "tmpfs", mount], capture_output=True).returncode:
            skipped.append(cid + " (cannot mount a tmpfs here; the ulimit rows cover a full disk)")
            continue
        argv = [a.replace("TMPFS", mount) for a in argv]
        words = words.replace("TMPFS", mount)
    pre = None
    if opt.get("fsize"):
        limit = opt["fsize"] * 1024

        def pre():
            import resource
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    if opt.get("nobody"):
        def pre():
            os.setgid(65534)
            os.setuid(65534)
    try:
        r = subprocess.run([REFSPLAT, *argv], capture_output=True, text=True, errors="replace", timeout=60, env=env,
                           preexec_fn=pre, cwd=work)
    except subprocess.TimeoutExpired:
        failures.append(f"{cid}: hung (no exit within 60 s)")
        continue
    got = first_error_line(r.stderr, want_code == USAGE)
    left = sorted(os.listdir(mount if mount else (opt.get("dir") or out)))
    if mount:
        subprocess.run(["umount", mount])
    problems = []
    if r.returncode < 0:
        problems.append(f"killed by signal {-r.returncode}")
    if r.returncode != want_code:
        problems.append(f"exit {r.returncode}, expected {want_code}")
    if words is not None and not got.startswith(words):
        problems.append(f"message '{got}', expected it to start with '{words}'")
    if "AddressSanitizer" in r.stderr or "runtime error:" in r.stderr:
        problems.append("a sanitizer report")
    keep = opt.get("keep", [])
    extra = [f for f in left if f not in keep]
    if extra:
        problems.append(f"left files behind: {extra}")
    if sorted(keep) != sorted(f for f in left if f in keep):
        problems.append(f"expected output {keep} missing")
    print(f"{'FAIL' if problems else 'ok  '} {cid}: exit {r.returncode}: {got[:110]}")
    if problems:
        failures.append(f"{cid}: " + "; ".join(problems))

os.chmod(ro, 0o755)
shutil.rmtree(work, ignore_errors=True)
for s in skipped:
    print(f"skipped {s}")
print(f"{len(cases) - len(failures) - len(skipped)} of {len(cases)} bad inputs handled as catalogued")
if failures:
    print("\n".join(failures))
    sys.exit(1)
if len(cases) - len(skipped) < 40:
    print("fewer than 40 cases ran")
    sys.exit(1)
