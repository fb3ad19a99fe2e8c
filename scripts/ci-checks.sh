#!/usr/bin/env bash
# The checks CI runs after the test suite (.ci/run), each a job of its own:
#   asan  the tests under AddressSanitizer and UndefinedBehaviorSanitizer (clang,
#         the "fuzz" preset, build-fuzz/), without the long scene and validation runs
#   fuzz  each libFuzzer target on a fixed seed and number of inputs (fuzz.sh --ci)
#   tsan  the threaded tests under ThreadSanitizer (the "tsan" preset, build-tsan/)
#   lint  clang-tidy and cppcheck (scripts/lint.sh), on build/'s compile commands
#
#   bash scripts/ci-checks.sh [asan] [fuzz] [tsan] [lint]    (default: all, in that order)
#
# docs/reliability.md says what each covers and why the lists are what they are.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=("$@")
[ ${#jobs[@]} -eq 0 ] && jobs=(asan fuzz tsan lint)
bash scripts/install-deps.sh --checks
# ccache (when installed) keys on paths relative to the clone, so that a
# fresh clone in another folder reuses what an earlier one compiled.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}" CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"

# Runs of whole scenes take minutes each under the sanitizers (10 to 30 times
# slower); the faster tests of the same modules go through the same code. Left
# out: the scene, validation, determinism and signal suites, the tests that
# took over 5 s under the sanitizers on the 2-core development machine, and
# those that cap the address space (ulimit -v), which the sanitizers' shadow
# memory cannot live under, and those that write VDB files (one hostile-input
# test, and the Blender add-on's, whose run is exported as volumes: the volume library's
# hash map, inlined from its headers, makes a misaligned downcast that the
# undefined-behaviour check stops at; docs/reliability.md). The tests run side
# by side, one per core.
# ctest's regular expressions take at most 9 groups in parentheses: past that
# the whole expression is refused and nothing is left out, so list names plainly.
readonly ASAN_SKIP='^(Scenes|Validation|Determinism|CliSignal|Bench)\.|^Checkpoint\.(Resume|ADamaged|AFlippedFrame)|'\
'^LatticeAtRest\.|^Momentum\.|^Dfsph\.(Keeps|Conserves)|^Compositions\.(Supersaturated|FogDroplets|Mixing|Glycol|PairForces|AnAerosol)|'\
'^ParticleLimit\.ParticlesThatEntrain|^Estimate\.PeakOf|^CellAverage\.RunsTheDefault|^Emitters\.(FractionalRates|ContinuousRate)|'\
'^Cli\.(ProgressIsPlain|ADensityRunaway|ANewRunReplaces)|^Colliders\.FallingColdSmoke|'\
'^Containers\.(UnionBottle|ClosedCylinder|LatticeAtRest|UnionOfStackedBoxes)|^Materials\.(RoughPlate|DepositionConserves)|'\
'^Schema\.(Ranges|Types|Required|Enums)AreTheLoaders|^CliRender\.|^RunRender\.|'\
'^Frames\.OpenRun|^Settling\.LoneParticles|^Conduction\.TwoSlabs|^Vorticity\.Confinement|'\
'^NotAFile\.AFifoIsRead|^NotAFile\.AMeshThatIsADevice|^NotAFile\.DevicesAreRefused|'\
'^InvisibleSmoke\.ValidateAndRun|^Blender\.|_NOT_BUILT$'
readonly ASAN_TARGETS=(test_cell_average test_checkpoint test_cli test_colliders test_compositions test_dfsph
  test_emitters test_estimate test_grid test_kernel test_mesh_io test_physics test_random_scenes
  test_shapes test_mesh_sdf test_containers test_materials test_pictures_api test_render
  test_scene_validation test_schema test_gas test_conduction test_settling test_vorticity
  test_untrusted_inputs test_run_folder test_schema_generated replay_scene replay_mesh replay_checkpoint replay_ply
  fuzz_scene fuzz_mesh fuzz_checkpoint fuzz_ply wisp_cli)
# The tests that run whole steps on one and two threads and compare the bytes.
readonly TSAN_TESTS='^Determinism\.(ClosedBoxWithCollisions|DefaultSceneDfsph)'

build() {  # preset, targets...
  local preset=$1; shift
  local dir=build-$preset
  # Configured every time (seconds), so that a folder from before a test module
  # was added knows its target.
  cmake --preset "$preset" >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log" >&2; exit 1; }
  echo "wisp: building $dir/ ($*)" >&2
  if ! cmake --build "$dir" -j"$(nproc)" --target "$@" >"$dir/build.log" 2>&1; then
    tail -n 40 "$dir/build.log" >&2
    exit 1
  fi
}

for job in "${jobs[@]}"; do
  start=$SECONDS
  case $job in
    asan)
      build fuzz "${ASAN_TARGETS[@]}"
      echo "wisp: tests under AddressSanitizer and UndefinedBehaviorSanitizer" >&2
      (cd build-fuzz && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
        UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 OMP_WAIT_POLICY=passive \
        ctest --output-on-failure --timeout 900 -j"$(nproc)" -E "$ASAN_SKIP")
      ;;
    fuzz)
      bash scripts/fuzz.sh --ci
      ;;
    tsan)
      build tsan test_determinism wisp_cli
      echo "wisp: threaded tests under ThreadSanitizer" >&2
      (cd build-tsan && OMP_TOOL_LIBRARIES=/usr/lib/llvm-14/lib/libarcher.so \
        TSAN_OPTIONS="ignore_noninstrumented_modules=1 halt_on_error=1" \
        ctest --output-on-failure --timeout 900 -R "$TSAN_TESTS")
      ;;
    lint)
      bash scripts/lint.sh
      ;;
    *) echo "ci-checks: unknown job $job (asan, fuzz, tsan, lint)" >&2; exit 2 ;;
  esac
  echo "wisp: $job passed in $((SECONDS - start)) s" >&2
  if [ -n "${WISP_CI_TIMES:-}" ]; then echo "$job $((SECONDS - start))" >>"$WISP_CI_TIMES"; fi
done
