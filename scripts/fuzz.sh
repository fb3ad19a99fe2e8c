#!/usr/bin/env bash
# Fuzzes what wisp reads from outside: scene files, OBJ and STL meshes,
# checkpoints and PLY frame files. Builds build-fuzz (clang, libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer) and runs each target for a
# while, two at a time.
#
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]   SECONDS per target (default 60);
#                                               TARGETs among: scene mesh checkpoint ply
#   bash scripts/fuzz.sh --ci [TARGET...]        what CI runs: a fixed seed and a fixed number
#                                               of inputs per target (about 30 s each here),
#                                               so that CI tries the same inputs every time
#
# The corpus grows in build-fuzz/corpus/<target>/ from one run to the next, so
# longer runs (an hour: bash scripts/fuzz.sh 3600) start where earlier ones
# stopped. An input that crashes, hangs, leaks or fails a target's check is
# kept in build-fuzz/artifacts/<target>/; once the bug is fixed, copy it into
# fuzz/regressions/<target>/, where ctest replays it on every build.
set -euo pipefail
cd "$(dirname "$0")/.."
ci=0
if [ "${1:-}" = "--ci" ]; then ci=1; shift; fi
seconds=60
# In --ci mode every argument names a target; otherwise the first is SECONDS.
if [ "$ci" = 0 ] && [ $# -gt 0 ]; then seconds=$1; shift; fi
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(scene mesh checkpoint ply)

if ! command -v clang++ >/dev/null; then
  echo "wisp: fuzzing needs clang (bash scripts/install-deps.sh --checks)" >&2
  exit 1
fi
bash scripts/install-deps.sh --checks
# The "fuzz" preset: the same folder serves the sanitizer run of the tests.
[ -f build-fuzz/CMakeCache.txt ] || cmake --preset fuzz >/dev/null
echo "wisp: building the fuzz targets in build-fuzz/" >&2
if ! cmake --build build-fuzz -j"$(nproc)" --target "${targets[@]/#/fuzz_}" replay_checkpoint replay_ply >build-fuzz/build.log 2>&1; then
  tail -n 40 build-fuzz/build.log >&2
  exit 1
fi
# Checkpoints and frames come from a simulation, so those targets make their own seeds.
build-fuzz/fuzz/replay_checkpoint --write-seeds build-fuzz/seeds/checkpoint >/dev/null
build-fuzz/fuzz/replay_ply --write-seeds build-fuzz/seeds/ply >/dev/null

seeds() {
  case $1 in
    scene) echo scenes tests/scenes ;;
    mesh) echo fuzz/seeds/mesh ;;
    checkpoint) echo build-fuzz/seeds/checkpoint ;;
    ply) echo build-fuzz/seeds/ply ;;
  esac
}
options() {
  case $1 in
    scene) echo -dict=fuzz/scene.dict -max_len=65536 ;;
    mesh) echo -max_len=65536 ;;
    checkpoint) echo -max_len=262144 ;;
    ply) echo -dict=fuzz/ply.dict -max_len=65536 ;;
  esac
}

# Inputs per target in --ci mode.
ci_runs() {
  case $1 in
    scene) echo 250000 ;;
    mesh) echo 1000000 ;;
    checkpoint) echo 5000 ;;
    ply) echo 200000 ;;
  esac
}

run_target() {
  local t=$1
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/artifacts/$t"
  local inputs=("build-fuzz/corpus/$t")
  for d in $(seeds "$t") "fuzz/regressions/$t"; do [ -d "$d" ] && inputs+=("$d"); done
  # shellcheck disable=SC2046
  local limit=(-max_total_time="$seconds")
  # A fresh corpus each time too, so that the inputs do not depend on earlier runs.
  if [ "$ci" = 1 ]; then limit=(-seed=1 -runs="$(ci_runs "$t")"); rm -rf "build-fuzz/corpus/$t"/*; fi
  "build-fuzz/fuzz/fuzz_$t" "${inputs[@]}" $(options "$t") "${limit[@]}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="build-fuzz/artifacts/$t/" \
    >"build-fuzz/fuzz_$t.log" 2>&1
}

summary() {
  local t=$1 log=build-fuzz/fuzz_$1.log
  local runs cov corpus
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  corpus=$(find "build-fuzz/corpus/$t" -type f | wc -l)
  echo "wisp: fuzz_$t: $runs inputs, $cov coverage points, corpus $corpus inputs"
}

if [ "$ci" = 1 ]; then
  echo "wisp: fuzzing ${targets[*]} with seed 1, a fixed number of inputs each, $(nproc) at a time" >&2
else
  echo "wisp: fuzzing ${targets[*]} for ${seconds} s each, $(nproc) at a time" >&2
fi
failed=()
pids=()
names=()
for t in "${targets[@]}"; do
  run_target "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$(nproc)" ]; then
    wait "${pids[0]}" || failed+=("${names[0]}")
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || failed+=("${names[$i]}")
done
for t in "${targets[@]}"; do summary "$t"; done
if [ ${#failed[@]} -gt 0 ]; then
  for t in "${failed[@]}"; do
    echo "wisp: fuzz_$t FAILED; the input is in build-fuzz/artifacts/$t/:" >&2
    ls "build-fuzz/artifacts/$t/" >&2
    grep -A 25 -m1 -E 'ERROR|SUMMARY|deadly signal|timeout' "build-fuzz/fuzz_$t.log" >&2 || tail -n 30 "build-fuzz/fuzz_$t.log" >&2
  done
  exit 1
fi
