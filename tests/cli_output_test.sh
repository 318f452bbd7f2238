#!/usr/bin/env bash
# The command line's outputs as a user meets them: a write that fails (here a
# file-size limit, as a full disk does) exits non-zero with the reason and
# leaves neither the image nor a temporary file; animate --time-series writes
# its GIF. Usage: cli_output_test.sh REFSPLAT
set -uo pipefail
refsplat=$1
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# 1. A write that runs out of room (RLIMIT_FSIZE: EFBIG, like ENOSPC).
( trap '' XFSZ; ulimit -f 16; "$refsplat" render --example tornado -o "$d/x.png" ) >"$d/out" 2>"$d/err"
status=$?
[ $status -ne 0 ] || fail "render into a full disk exited 0"
grep -q "cannot write $d/x.png: File too large" "$d/err" || fail "no reason given: $(cat "$d/err")"
[ -z "$(ls -A "$d" | grep -v '^out$\|^err$')" ] || fail "left files behind: $(ls -A "$d")"
( trap '' XFSZ; ulimit -f 16; "$refsplat" animate --example tornado --frames 2 -o "$d/f_%02d.png" ) >"$d/out" 2>"$d/err"
[ $? -ne 0 ] || fail "animate into a full disk exited 0"
ls "$d" | grep -q '\.tmp' && fail "animate left temporary files: $(ls -A "$d")"

# 2. Outputs are checked before the work: a GIF into a missing directory
# fails before the first frame, so no frame is written either.
"$refsplat" animate --example tornado --frames 2 -o "$d/g_%02d.png" --gif "$d/nodir/g.gif" >"$d/out" 2>"$d/err" &&
  fail "animate into a missing directory exited 0"
grep -q "directory $d/nodir does not exist" "$d/err" || fail "no reason given: $(cat "$d/err")"
ls "$d" | grep -q '^g_' && fail "frames were rendered before the GIF's directory was checked"
"$refsplat" render --example tornado -o "$d/nodir/x.png" >"$d/out" 2>"$d/err" && fail "render into a missing directory exited 0"
grep -q "points" "$d/out" && fail "render did the work before checking its output"

# 3. A camera that misses most of the volume is pointed out.
echo '{"data": {"procedural": "tornado", "size": 12}, "camera": {"projection": "perspective", "eye": [0.5, 0.5, 0.6], "target": [0.5, 0.5, 0]}, "image": {"width": 64, "height": 64}}' >"$d/near.json"
"$refsplat" render "$d/near.json" -o "$d/near.png" >"$d/out" 2>"$d/err" || fail "render near.json: $(cat "$d/err")"
grep -q "warning: .* primitives (.*%) were culled" "$d/err" || fail "no warning for a mostly culled frame: $(cat "$d/err")"
"$refsplat" render --example tornado -o "$d/ok.png" >"$d/out" 2>"$d/err"
grep -q "warning" "$d/err" && fail "a warning for a framed scene: $(cat "$d/err")"

# 4. Progress: on a terminal for work over a second, never in a pipe, not with --quiet.
if command -v script >/dev/null; then
  echo '{"technique": "line-bundles", "data": {"procedural": "tornado", "size": 48}, "image": {"width": 768, "height": 768}}' >"$d/slow.json"
  script -qc "'$refsplat' render '$d/slow.json' -o '$d/slow.png' --threads 1" /dev/null >"$d/tty" 2>&1 || fail "render under a terminal"
  grep -aq 'drawing \[' "$d/tty" || fail "no progress on a terminal: $(tr '\r' '\n' <"$d/tty" | tail -3)"
  script -qc "'$refsplat' render '$d/slow.json' -o '$d/slow.png' --threads 1 --quiet" /dev/null >"$d/tty" 2>&1
  grep -aq 'drawing \[' "$d/tty" && fail "progress despite --quiet"
  "$refsplat" render "$d/slow.json" -o "$d/slow.png" --threads 1 >"$d/out" 2>"$d/err"
  grep -q $'\r' "$d/err" "$d/out" && fail "progress written to a pipe"
fi

# 5. Load only what a command needs: --help and a PNG render load none of
# OpenImageIO's libraries (they took 0.19 s of every start); an EXR does,
# through the image plugin, which a copied program finds by REFSPLAT_PLUGIN_DIR.
LD_DEBUG=files "$refsplat" --help >/dev/null 2>"$d/ld"
grep -q OpenImageIO "$d/ld" && fail "--help loads OpenImageIO"
LD_DEBUG=files "$refsplat" render --example tornado -o "$d/p.png" >/dev/null 2>"$d/ld"
grep -q OpenImageIO "$d/ld" && fail "a PNG render loads OpenImageIO"
LD_DEBUG=files "$refsplat" render --example tornado -o "$d/p.exr" >/dev/null 2>"$d/ld"
grep -q "librefsplat_images" "$d/ld" || fail "an EXR render did not load the image plugin"
mkdir "$d/alone" && cp "$refsplat" "$d/alone/refsplat"
"$d/alone/refsplat" render --example tornado -o "$d/alone.exr" >"$d/out" 2>"$d/err" && fail "an EXR without the plugin exited 0"
grep -q "cannot find librefsplat_images.so" "$d/err" || fail "no clear message without the plugin: $(cat "$d/err")"
REFSPLAT_PLUGIN_DIR="$(dirname "$refsplat")" "$d/alone/refsplat" render --example tornado -o "$d/alone.exr" >"$d/out" 2>"$d/err" ||
  fail "REFSPLAT_PLUGIN_DIR: $(cat "$d/err")"

# 6. animate --time-series --gif: one frame per step, and the GIF.
if command -v ncgen >/dev/null; then
  cat >"$d/ts.cdl" <<'CDL'
netcdf ts {
dimensions: time = UNLIMITED ; z = 3 ; y = 3 ; x = 3 ;
variables: double time(time) ; float density(time, z, y, x) ;
data:
 time = 0, 1, 2 ;
 density = 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26,
   1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27,
   2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28 ;
}
CDL
  ncgen -o "$d/ts.nc" "$d/ts.cdl" || fail "ncgen"
  echo '{"data": {"file": "ts.nc"}, "scalar": "density", "image": {"width": 32, "height": 32}}' >"$d/ts.json"
  "$refsplat" animate "$d/ts.json" --time-series -o "$d/t_%02d.png" --gif "$d/ts.gif" >"$d/out" 2>"$d/err" ||
    fail "animate --time-series: $(cat "$d/err")"
  [ -s "$d/ts.gif" ] || fail "animate --time-series --gif wrote no GIF"
  [ -s "$d/t_02.png" ] || fail "animate --time-series wrote no frame per step"

  # 7. Time-evolving hairs: each step drawn with the next (one frame fewer);
  # the last step alone is refused with the key's name.
  ones=$(printf '1, %.0s' $(seq 80))1
  {
    echo 'netcdf w { dimensions: time = UNLIMITED ; z = 3 ; y = 3 ; x = 3 ;'
    echo 'variables: double time(time) ; float u(time, z, y, x) ; float v(time, z, y, x) ;'
    echo "data: time = 0, 1, 2 ; u = $ones ; v = $(seq -s ', ' 1 81) ; }"
  } >"$d/w.cdl"
  ncgen -o "$d/w.nc" "$d/w.cdl" || fail "ncgen w"
  echo '{"technique": "hair-splats", "data": {"file": "w.nc", "vector": ["u", "v"]}, "scalar": "wind_magnitude",
         "hairs": {"time_evolving": true}, "image": {"width": 32, "height": 32}}' >"$d/w.json"
  "$refsplat" animate "$d/w.json" --time-series -o "$d/w_%02d.png" >"$d/out" 2>"$d/err" ||
    fail "animate --time-series of time-evolving hairs: $(cat "$d/err")"
  [ -s "$d/w_01.png" ] && [ ! -e "$d/w_02.png" ] || fail "time-evolving hairs: not one frame per step but the last"
  sed 's/"vector": \["u", "v"\]/"vector": ["u", "v"], "time_step": 2/' "$d/w.json" >"$d/w2.json"
  "$refsplat" render "$d/w2.json" -o "$d/w2.png" >"$d/out" 2>"$d/err" && fail "time-evolving hairs on the last step exited 0"
  grep -q "hairs.time_evolving needs the time step after 2" "$d/err" || fail "last step: $(cat "$d/err")"
  [ ! -e "$d/w2.png" ] || fail "a failed render left an image"
fi

# 8. The Hair Splats gallery writes its six sheets.
"$refsplat" gallery hair-splats --panel-size 48 -o "$d/hg" >"$d/out" 2>"$d/err" || fail "gallery hair-splats: $(cat "$d/err")"
[ "$(ls "$d/hg" | wc -l)" -eq 6 ] || fail "gallery hair-splats wrote $(ls "$d/hg" | wc -l) sheets, not 6"
"$refsplat" gallery noise-splats --panel-size 48 -o "$d/ng" >"$d/out" 2>"$d/err" || fail "gallery noise-splats: $(cat "$d/err")"
[ "$(ls "$d/ng" | wc -l)" -eq 8 ] || fail "gallery noise-splats wrote $(ls "$d/ng" | wc -l) sheets, not 8"
# A noise scene without its noise field is refused with the key.
echo '{"technique": "noise-splats"}' >"$d/n.json"
"$refsplat" render "$d/n.json" -o "$d/n.png" >"$d/out" 2>"$d/err" && fail "a noise scene without noise.field exited 0"
grep -q "noise.field: missing" "$d/err" || fail "noise.field: $(cat "$d/err")"
echo "cli outputs: ok"
