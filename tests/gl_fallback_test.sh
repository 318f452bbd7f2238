#!/usr/bin/env bash
# refsplat-gl falls back to OSMesa where EGL cannot make a context: with no
# EGL vendor library (glvnd finds none at the path given), `--context auto`
# must still replay the DrawList, through OSMesa, and match EGL's image hash
# where EGL works. Exit 77 (skipped) where libOSMesa is not installed.
# Usage: gl_fallback_test.sh REFSPLAT REFSPLAT_GL
set -euo pipefail
refsplat="$1" refsplat_gl="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$refsplat" record --example tornado -o "$work/t.rsdl" > /dev/null
status=0
out=$(__EGL_VENDOR_LIBRARY_FILENAMES="$work/none.json" "$refsplat_gl" "$work/t.rsdl" -o "$work/fallback.png" 2>&1) || status=$?
echo "$out"
if [ "$status" -ne 0 ]; then
  case "$out" in *"cannot be loaded"*) echo "skipped: libOSMesa is not installed"; exit 77 ;; esac
  exit 1
fi
case "$out" in *"(osmesa)"*) ;; *) echo "FAIL: the fallback did not use OSMesa"; exit 1 ;; esac
# And --context egl must fail there, with a message, and leave no image.
if __EGL_VENDOR_LIBRARY_FILENAMES="$work/none.json" "$refsplat_gl" "$work/t.rsdl" -o "$work/egl.png" --context egl 2> "$work/err"; then
  echo "FAIL: --context egl succeeded without an EGL vendor"; exit 1
fi
grep -q "EGL" "$work/err" || { echo "FAIL: no EGL error message"; cat "$work/err"; exit 1; }
[ ! -e "$work/egl.png" ] || { echo "FAIL: a failed replay wrote an image"; exit 1; }
# Where EGL works, both kinds of context give the same image (both are Mesa).
if egl=$("$refsplat_gl" "$work/t.rsdl" -o "$work/egl.png" --context egl 2>/dev/null); then
  echo "$egl"
  case "$egl" in *llvmpipe*) [ "${egl##*hash }" = "${out##*hash }" ] || { echo "FAIL: EGL and OSMesa llvmpipe differ"; exit 1; } ;; esac
fi
echo "ok"
