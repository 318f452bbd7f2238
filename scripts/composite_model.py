#!/usr/bin/env python3
"""The compositing model of docs/clusters.md: per-rank bytes, messages and
fold work of one sort-last frame for direct-send (refsplat's), binary swap
and radix-k (the algorithms IceT uses), and the time they predict from
per-byte, per-message and per-pixel costs.

Usage: composite_model.py FOLD_NS_PER_PIXEL BYTES_PER_SECOND COVERAGE_AT_64 [LATENCY_US]
  FOLD_NS_PER_PIXEL  measured: one layer folded into one pixel (bench_cluster BM_FoldLayers)
  BYTES_PER_SECOND   measured: the exchange's throughput
  COVERAGE_AT_64     measured: the share of the image a brick's rectangle covers, at 64 bricks
  LATENCY_US         per message; assumed (default 2, an InfiniBand-class network)
Prints a Markdown table for a 4K image (3840 x 2160) at 8 to 1,024 ranks.
"""
import math
import sys

fold_ns = float(sys.argv[1])
beta = float(sys.argv[2])
coverage_64 = float(sys.argv[3])
alpha = float(sys.argv[4]) * 1e-6 if len(sys.argv) > 4 else 2e-6
N = 3840 * 2160
LAYER_BYTES = 32  # refsplat's layers: add and keep, 4 floats each
IMAGE_BYTES = 16  # a premultiplied float RGBA partial image (binary swap, radix-k)


def direct_send(p, coverage):
    # One brick per rank; its layer covers `coverage` of the image; the
    # image is cut into p bands. A rank sends its layer's pieces of the
    # other bands and folds every layer's piece of its own.
    out = coverage * N * LAYER_BYTES * (p - 1) / p
    messages = min(p - 1, math.ceil(coverage * p) + 1)
    fold = p * coverage * N / p
    return out, messages, fold


def binary_swap(p):
    rounds = int(math.log2(p))
    return N * IMAGE_BYTES * (1 - 1 / p), rounds, N * (1 - 1 / p)


def radix_k(p, k=8):
    rounds, left, messages = 0, p, 0
    while left > 1:
        f = min(k, left)
        while left % f:
            f -= 1
        messages += f - 1
        left //= f
        rounds += 1
    return N * IMAGE_BYTES * (1 - 1 / p), messages, N * (1 - 1 / p)


def t(bytes_, messages, fold):
    return bytes_ / beta + messages * alpha + fold * fold_ns * 1e-9


print("| ranks | direct-send, dense: MB, msgs, s | direct-send, bricks: MB, msgs, s | binary swap: MB, msgs, s "
      "| radix-k (k = 8): MB, msgs, s |")
print("|---|---|---|---|---|")
for p in [8, 16, 32, 64, 128, 256, 512, 1024]:
    # A brick's rectangle shrinks with its projected area, as p^(-2/3).
    sparse = min(1.0, coverage_64 * (p / 64) ** (-2 / 3))
    cells = []
    for b, m, f in [direct_send(p, 1.0), direct_send(p, sparse), binary_swap(p), radix_k(p)]:
        cells.append(f"{b / 1e6:.0f}, {m}, {t(b, m, f):.3f}")
    print(f"| {p} | " + " | ".join(cells) + " |")
print(f"\nEvery algorithm then gathers the image at rank 0: {N * IMAGE_BYTES / 1e6:.0f} MB, "
      f"{N * IMAGE_BYTES / beta:.3f} s at this throughput.")
