#!/usr/bin/env bash
# tools/check-layers.py on a copy of the library's sources: it passes as they are, and fails,
# naming the line, once an upward include, a sibling kernel's include or a library outside its
# wall is planted.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
check="$root/tools/check-layers.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$root/src" "$root/include" "$tmp/"
python3 "$check" "$tmp"

expect_failure() {  # FILE LINE EXPECTED: plant LINE at the end of FILE, expect EXPECTED
  cp "$tmp/$1" "$tmp/$1.orig"
  echo "$2" >> "$tmp/$1"
  if out=$(python3 "$check" "$tmp" 2>/dev/null); then
    echo "check-layers passed with '$2' in $1" >&2
    exit 1
  fi
  grep -qF "$1:" <<<"$out" && grep -qF "$3" <<<"$out" || { echo "unexpected: $out" >&2; exit 1; }
  mv "$tmp/$1.orig" "$tmp/$1"
}
expect_failure src/mesh/triangle_mesh.h '#include "model/model.h"' "from layer model above mesh"
expect_failure src/geometry/obstacles.h '#include "sim/step.h"' "from layer sim above geometry"
expect_failure src/flow/dipole.h '#include "control/pd.h"' "sibling kernels"
expect_failure src/model/model.cc '#include <btBulletDynamicsCommon.h>' "outside its wall"
expect_failure include/snookie/types.h '#include "snookie/world.h"' "from layer api above base"
python3 "$check" "$tmp"
echo "check-layers: passes on the tree, fails on each planted include"
