#!/usr/bin/env python3
"""The scaling table and plot of docs/performance.md, from bench_scaling's
Google Benchmark JSON.

Usage: scaling_table.py SCALING.json OUT_DIR
Prints the Markdown table; writes OUT_DIR/scaling.svg, and OUT_DIR/scaling.png
when chromium is there to draw the SVG (headless).
"""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

rows = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "min":
        continue
    # BM_Scaling/size:64/pixels:512/real_time
    parts = dict(p.split(":") for p in b["name"].split("/")[1:] if ":" in p)
    key = (int(parts["size"]), int(parts["pixels"]))
    seconds = b["real_time"] / 1e3  # kMillisecond
    if key not in rows or seconds < rows[key]["s"]:
        rows[key] = dict(s=seconds, splat=b["s_per_splat"], frag=b["s_per_fragment"], mb=b["peak_MB"],
                         bpp=b["peak_B_per_point"], frags=b["fragments"], chunks=b["chunks"])

print("| points | pixels | frame | per splat | per fragment | fragments | DrawList chunks | peak RSS | per grid point |")
print("|---|---|---|---|---|---|---|---|---|")
for (n, px), r in sorted(rows.items()):
    print(f"| {n}³ | {px}² | {r['s']:.3f} s | {r['splat'] * 1e9:.0f} ns | {r['frag'] * 1e9:.1f} ns | "
          f"{r['frags'] / 1e6:.1f} M | {r['chunks']:.0f} | {r['mb']:.0f} MB | {r['bpp']:.0f} B |")

# A log-log plot: frame time against grid points, one line per image size.
W, H, L, R, T, B = 720, 480, 80, 150, 30, 60
sizes = sorted({n for n, _ in rows})
pixels = sorted({p for _, p in rows})
xs = [n ** 3 for n in sizes]
ts = [r["s"] for r in rows.values()]
x0, x1 = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
y0, y1 = math.floor(math.log10(min(ts))), math.ceil(math.log10(max(ts)))


def px(x):
    return L + (math.log10(x) - x0) / (x1 - x0) * (W - L - R)


def py(y):
    return H - B - (math.log10(y) - y0) / (y1 - y0) * (H - T - B)


svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="13">',
       f'<rect width="{W}" height="{H}" fill="white"/>']
for e in range(y0, y1 + 1):
    y = py(10 ** e)
    svg.append(f'<line x1="{L}" x2="{W - R}" y1="{y:.1f}" y2="{y:.1f}" stroke="#ddd"/>')
    svg.append(f'<text x="{L - 8}" y="{y + 4:.1f}" text-anchor="end">{10.0 ** e:g} s</text>')
for n, x in zip(sizes, xs):
    svg.append(f'<line x1="{px(x):.1f}" x2="{px(x):.1f}" y1="{T}" y2="{H - B}" stroke="#ddd"/>')
    svg.append(f'<text x="{px(x):.1f}" y="{H - B + 18}" text-anchor="middle">{n}³</text>')
svg.append(f'<text x="{(L + W - R) / 2}" y="{H - 15}" text-anchor="middle">grid points (every point a splat)</text>')
svg.append(f'<text x="18" y="{(T + H - B) / 2}" transform="rotate(-90 18 {(T + H - B) / 2})" '
           'text-anchor="middle">frame time, 2 threads</text>')
colours = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a"]
# The end labels, pushed apart where the lines end close together (at 256³
# the smaller images' times nearly meet), at least a text line apart.
end_y = {p: py(rows[(max(n for n in sizes if (n, p) in rows), p)]["s"]) + 4 for p in pixels}
label_y = {}
for p in sorted(pixels, key=lambda p: end_y[p]):  # top to bottom
    label_y[p] = max([end_y[p]] + [y + 14 for y in label_y.values()])
for i, p in enumerate(pixels):
    pts = [(px(n ** 3), py(rows[(n, p)]["s"])) for n in sizes if (n, p) in rows]
    c = colours[i % len(colours)]
    svg.append('<polyline fill="none" stroke-width="2" stroke="%s" points="%s"/>' %
               (c, " ".join(f"{x:.1f},{y:.1f}" for x, y in pts)))
    for x, y in pts:
        svg.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="3.5" fill="{c}"/>')
    svg.append(f'<text x="{pts[-1][0] + 10:.1f}" y="{label_y[p]:.1f}" fill="{c}">{p}² pixels</text>')
# The slope of a cost proportional to the points, for the eye.
a, b = xs[0], xs[-1]
ref = rows[(sizes[0], pixels[0])]["s"]
svg.append(f'<line x1="{px(a):.1f}" y1="{py(ref):.1f}" x2="{px(b):.1f}" y2="{py(ref * b / a):.1f}" '
           'stroke="#888" stroke-dasharray="5,4"/>')
m = xs[len(xs) // 2]  # the label halfway along, left of the line
svg.append(f'<text x="{px(m) - 8:.1f}" y="{py(ref * m / a):.1f}" text-anchor="end" fill="#888">∝ points</text>')
svg.append("</svg>")

out = sys.argv[2]
svg_path = os.path.join(out, "scaling.svg")
with open(svg_path, "w") as f:
    f.write("\n".join(svg) + "\n")
chromium = shutil.which("chromium") or shutil.which("chromium-browser")
if chromium:
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", f"--user-data-dir={profile}",
                        f"--window-size={W},{H}", "--hide-scrollbars",
                        f"--screenshot={os.path.abspath(os.path.join(out, 'scaling.png'))}",
                        "file://" + os.path.abspath(svg_path)], check=True, capture_output=True)
