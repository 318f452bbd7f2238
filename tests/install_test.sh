#!/usr/bin/env bash
# The installed package as a user meets it: `cmake --install` into a
# temporary prefix; every installed header compiles on its own; the example
# consumer (examples/consumer) configures with find_package(refsplat 0.2),
# builds against the shared and the static library, runs, and draws what
# `refsplat render` draws; pkg-config describes the library; the installed
# Python module imports and renders.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -euo pipefail
build=$1 src=$2 python=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" || fail "cmake --install: $(tail -5 "$tmp/install.log")"
inc="$tmp/prefix/include"
[ -f "$inc/refsplat/refsplat.h" ] || fail "no include/refsplat/refsplat.h"
if find "$inc" -name '*_p.h' | grep -q .; then fail "private headers installed: $(find "$inc" -name '*_p.h')"; fi

# Each installed header on its own (so none needs a header that was not installed).
find "$inc/refsplat" -name '*.h' | sort >"$tmp/headers"
xargs -P2 -I{} sh -c 'echo "#include \"{}\"" | c++ -std=c++20 -fsyntax-only -I"$1" -I"$1/refsplat" -x c++ - ||
  { echo "does not compile alone: {}"; exit 255; }' _ "$inc" <"$tmp/headers" || fail "an installed header needs something not installed"

cmake -S "$src/examples/consumer" -B "$tmp/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" >"$tmp/configure.log" 2>&1 ||
  fail "configuring the consumer: $(tail -20 "$tmp/configure.log")"
cmake --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || fail "building the consumer: $(tail -20 "$tmp/build.log")"

cat >"$tmp/scene.json" <<'JSON'
{"data": {"procedural": "tornado", "size": 24}, "selection": {"range": [0.08, 10]}, "image": {"width": 128, "height": 128}}
JSON
want=$("$tmp/prefix/bin/refsplat" render "$tmp/scene.json" -o "$tmp/cli.png" | sed -n 's/.*hash \([0-9a-f]*\).*/\1/p')
[ -n "$want" ] || fail "the installed refsplat rendered nothing"
for exe in consumer consumer_static; do
  # Run from elsewhere: the plugins are found beside the library, not the build tree.
  out=$(cd / && env -u REFSPLAT_PLUGIN_DIR "$tmp/consumer/$exe" "$tmp/$exe.png") || fail "$exe failed: $out"
  got=$(sed -n 's/.*hash \([0-9a-f]*\).*/\1/p' <<<"$out")
  [ "$got" = "$want" ] || fail "$exe drew hash $got, refsplat render $want"
  cmp -s "$tmp/cli.png" "$tmp/$exe.png" || fail "$exe wrote other PNG bytes than refsplat render"
done

flags=$(PKG_CONFIG_PATH="$tmp/prefix/lib/pkgconfig" pkg-config --cflags --libs refsplat) || fail "pkg-config refsplat"
c++ -std=c++20 "$src/examples/consumer/main.cpp" $flags -Wl,-rpath,"$tmp/prefix/lib" -o "$tmp/pc_consumer" ||
  fail "building with pkg-config's flags ($flags)"
got=$("$tmp/pc_consumer" "$tmp/pc.png" | sed -n 's/.*hash \([0-9a-f]*\).*/\1/p')
[ "$got" = "$want" ] || fail "the pkg-config build drew hash $got"

if [ -n "$python" ]; then
  site=$(find "$tmp/prefix" -name 'refsplat*.so' -path '*dist-packages*' -printf '%h\n' | head -1)
  [ -n "$site" ] || fail "no installed Python module"
  (cd / && PYTHONPATH="$site" "$python" -c "
import refsplat
a = refsplat.render({'data': {'size': 12}, 'image': {'width': 32, 'height': 32}})
assert a.shape == (32, 32, 4) and a.max() > 0, a.shape
print('python', refsplat.__version__)") || fail "the installed Python module"
fi
echo "install: headers, CMake package (shared and static), pkg-config and Python module work from $tmp/prefix"
