#!/usr/bin/env bash
# Determinism contract 3 (DESIGN.md): every transcendental function that can
# reach a pixel goes through util/pinned_math.h. Fails, naming file and line,
# on a direct call of one in src/ (std::exp, exp, expf, ...) outside it.
set -euo pipefail
cd "$(dirname "$0")/../src"
fns='sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|asinh|acosh|atanh|exp|exp2|expm1|log|log2|log10|log1p|pow|cbrt|hypot|erf|erfc|tgamma|lgamma'
# std::f(, ::f(, f( or ff( as a call, not a member (.f( ->f() or part of a name.
pattern="(^|[^A-Za-z0-9_.>:]|std::|(^|[^A-Za-z0-9_:])::)(${fns})f?[[:space:]]*\\("
# Comments are dropped before matching ("// 1 / tan(fovy / 2)" is no call).
hits=$(grep -rn '' --include='*.cpp' --include='*.h' . | grep -v '^./util/pinned_math.h:' |
       sed -E 's|//.*$||' | grep -E "^[^:]+:[0-9]+:.*${pattern}" || true)
if [ -n "$hits" ]; then
  echo "direct transcendental calls outside util/pinned_math.h (route them through refsplat::pm):"
  echo "$hits"
  exit 1
fi
echo "pinned math: no direct transcendental calls in src/"
