#!/usr/bin/env bash
# Builds the libFuzzer targets with clang and runs one for MINUTES minutes.
#   tools/fuzz.sh world|mesh MINUTES [BUILD_DIR [LIBFUZZER_FLAG ...]]
# e.g. `tools/fuzz.sh mesh 10 build/fuzz -fork=1 -ignore_timeouts=1` keeps going past timeouts.
# Seeds: worlds/*.yaml and tests/data/malformed/*.yaml for the world loader; assets/ and
# tests/data/malformed_meshes/ for the mesh loader (the first byte of a mesh input picks the
# format: 0 obj, 1 stl, 2 ply, 3 off, 4 gltf, 5 glb). The corpus grows in BUILD_DIR/corpus-TARGET;
# crashes land in BUILD_DIR/findings-TARGET.
set -euo pipefail
target=${1:?usage: tools/fuzz.sh world|mesh MINUTES [BUILD_DIR]}
minutes=${2:?usage: tools/fuzz.sh world|mesh MINUTES [BUILD_DIR]}
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${3:-$root/build/fuzz}")
shift $(( $# < 3 ? $# : 3 ))
case $target in world|mesh) ;; *) echo "unknown target '$target'; expected world or mesh" >&2; exit 2 ;; esac

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DSNOOKIE_BUILD_FUZZ=ON -DSNOOKIE_BUILD_TESTS=OFF \
  -DSNOOKIE_BUILD_BENCH=OFF -DSNOOKIE_BUILD_RENDER=OFF >/dev/null
cmake --build "$build" --target "${target}_fuzz"

corpus=$build/corpus-$target
findings=$build/findings-$target
mkdir -p "$corpus" "$findings"
if [ "$target" = world ]; then
  # The target resolves relative paths against worlds/, as the worlds' own seeds expect; the
  # malformed worlds name their vehicle and mesh files relative to tests/data/malformed, so
  # their copies name them by absolute path, and each seed fails as it does in the tests.
  cp "$root"/worlds/*.yaml "$corpus"/
  for f in "$root"/tests/data/malformed/*.yaml; do
    sed -E "s#(file: *)([^/ ,}\"'][^,}]*)#\1$root/tests/data/malformed/\2#" "$f" > "$corpus/malformed-$(basename "$f")"
  done
else
  # One seed per file, prefixed with the byte of its format.
  for f in "$root"/assets/* "$root"/tests/data/malformed_meshes/*; do
    case ${f##*.} in obj) b=0 ;; stl) b=1 ;; ply) b=2 ;; off) b=3 ;; gltf) b=4 ;; glb) b=5 ;; *) continue ;; esac
    { printf "\\$(printf '%03o' "$b")"; cat "$f"; } > "$corpus/seed-$(basename "$f")"
  done
fi
cd "$findings"
exec "$build/tests/fuzz/${target}_fuzz" -max_total_time=$((minutes * 60)) -print_final_stats=1 \
  -max_len=1048576 -rss_limit_mb=3072 -timeout=30 "$@" "$corpus"
