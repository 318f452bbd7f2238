#!/usr/bin/env bash
# The module layering (DESIGN.md, docs/architecture.md), checked on every
# #include "module/..." in src/, and no test or benchmark including a
# tools/ header. The CMake targets link the same way; this check catches a
# wrong include that a header-only use would hide from the linker.
set -euo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [util]="util"
  [raster]="raster util"
  [volume]="volume util"
  [scene]="scene raster volume util"
  [splat]="splat scene raster volume util"
  [io]="io scene splat raster volume util"
  [demo]="demo splat raster util"
  [glreplay]="glreplay raster util"
  [conformance]="conformance io scene splat raster volume util"
  [cluster]="cluster io scene splat raster volume util"
)
status=0
for dir in src/*/; do
  module=$(basename "$dir")
  if [ -z "${allowed[$module]+x}" ]; then
    echo "src/$module: a module this check does not know; add it to tests/check_layering.sh and docs/architecture.md"
    status=1
    continue
  fi
  while IFS= read -r hit; do
    [ -z "$hit" ] && continue
    used=$(sed -E 's|.*#include "([a-z_]+)/.*|\1|' <<<"$hit")
    if ! grep -qw "$used" <<<"${allowed[$module]}"; then
      echo "$hit: src/$module may not include $used (allowed: ${allowed[$module]})"
      status=1
    fi
  done < <(grep -rnE '^#include "[a-z_]+/' "$dir" || true)
done
# Tests and benchmarks use the library, not the command line's sources.
if grep -rnE '^#include "(gallery|refsplat)\.h"' tests bench; then
  echo "tests and benchmarks may not include tools/ headers"
  status=1
fi
[ $status -eq 0 ] && echo "layering: every include in src/ follows the module dependencies"
exit $status
