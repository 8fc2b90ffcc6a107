#!/usr/bin/env bash
# One batch run five ways -- one job, two jobs, two MPI ranks, and two shards merged -- must give
# the same rows (all but the wall-clock time). Also: merge refuses a shard given twice and says
# what is missing; a bad spec under mpirun ends every rank with exit 2 and writes nothing.
# Usage: batch_mpi_test.sh SNOOKIE MPIRUN WORLDS_DIR
set -euo pipefail
snookie=$1 mpirun=$2 worlds=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
# OpenMPI's own start-up allocations are reported as leaks at exit under LeakSanitizer (the
# sanitizer build): the ranks run without leak detection; the batch code is leak-checked by
# the other batch tests.
mpi=(env "ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
     "$mpirun" --allow-run-as-root --oversubscribe -np 2)

cat >"$dir/spec.yaml" <<YAML
world:
  vehicle: {file: $worlds/vehicles/snookie.yaml}
  start: {position: [0, 0, -2], velocity: [0.1, 0, 0]}
  mission: {speed: 0.1, depth: 2, avoidance: {}}
  simulation: {duration: 6, dt: 0.002}
seed: 17
runs_per_point: 5
vary:
  mission.avoidance.criterion: {grid: [both, norm]}
  mission.avoidance.norm_threshold_mv: {latin_hypercube: [0.5, 2.0]}
generate:
  - {type: cylinders, count: 6, radius: {uniform: [0.05, 0.1]}, spacing: 0.1,
     region: {min: [0.4, -1, -3], max: [1.4, 1, -1]}}
YAML

"$snookie" -q batch run "$dir/spec.yaml" -o "$dir/one.sqlite" --jobs 1
"$snookie" -q batch run "$dir/spec.yaml" -o "$dir/two.sqlite" --jobs 2
"${mpi[@]}" "$snookie" -q batch run "$dir/spec.yaml" -o "$dir/ranks.sqlite"
"$snookie" -q batch run "$dir/spec.yaml" -o "$dir/s0.sqlite" --shard 0/2
"$snookie" -q batch run "$dir/spec.yaml" -o "$dir/s1.sqlite" --shard 1/2
"$snookie" -q batch merge -o "$dir/merged.sqlite" "$dir/s0.sqlite" "$dir/s1.sqlite"

python3 - "$dir" <<'PY'
import sqlite3, sys
d = sys.argv[1]
def rows(name):
    c = sqlite3.connect(f"{d}/{name}.sqlite")
    cols = [r[1] for r in c.execute("PRAGMA table_info(runs)") if r[1] != "wall_s"]
    q = ", ".join(f'"{x}"' for x in cols)
    return c.execute(f"SELECT {q} FROM runs ORDER BY point, run").fetchall()
one = rows("one")
assert len(one) == 10, len(one)
assert len({r[2] for r in one}) == 10  # ten seeds
for name in ["two", "ranks", "merged"]:
    other = rows(name)
    assert other == one, f"{name} differs from one job"
s0, s1 = rows("s0"), rows("s1")
assert len(s0) == 5 and len(s1) == 5 and not set(s0) & set(s1)
print("same rows: one job, two jobs, two ranks, two shards merged")
PY

# A shard given twice is refused, and nothing is written; a missing shard is named.
if "$snookie" -q batch merge -o "$dir/twice.sqlite" "$dir/s0.sqlite" "$dir/s0.sqlite" 2>"$dir/err"; then
  echo "merge took a shard twice" >&2; exit 1
fi
grep -q "given twice" "$dir/err"
test ! -e "$dir/twice.sqlite"
"$snookie" batch merge -o "$dir/half.sqlite" "$dir/s0.sqlite" 2>"$dir/err"
grep -q "5 runs missing" "$dir/err"

# A bad spec under two ranks: exit 2 (not a hang), no results file.
printf 'base: %s/fig9_wall45.yaml\nvary:\n  mission.speed: {uniform: [1, 0]}\n' "$worlds" >"$dir/bad.yaml"
set +e
timeout 60 "${mpi[@]}" "$snookie" -q batch run "$dir/bad.yaml" -o "$dir/bad.sqlite" 2>"$dir/err"
status=$?
set -e
if [ "$status" -eq 0 ] || [ "$status" -eq 124 ]; then
  echo "a bad spec under mpirun gave status $status" >&2; exit 1
fi
grep -q "vary.mission.speed.uniform" "$dir/err"
test ! -e "$dir/bad.sqlite"
echo "batch_mpi_test: ok"
