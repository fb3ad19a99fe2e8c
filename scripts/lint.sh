#!/usr/bin/env bash
# Static checks: clang-tidy with the checks in .clang-tidy, and cppcheck's
# warning, performance and portability checks, over wisp's own code (src/, python/src/,
# apps/, validation/, fuzz/). Any finding fails. docs/reliability.md lists the
# checks and why. Needs the compile commands of a build (bash scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WISP_BUILD_DIR:-build}
if [ ! -f "$build/compile_commands.json" ]; then
  echo "wisp: $build/compile_commands.json is missing; build first (bash scripts/build.sh)" >&2
  exit 1
fi
mapfile -t sources < <(git ls-files 'src/*.cpp' 'apps/*.cpp' 'validation/*.cpp' 'fuzz/*.cpp' 'python/src/*.cpp')

# Results are kept outside the clone, keyed by everything a file's findings
# depend on: its text, every header it includes (from the build's dependency
# files), its compile command, .clang-tidy and the tool's version. A file
# whose key passed before is not checked again.
cache=${WISP_LINT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/wisp-lint}
mkdir -p "$cache/clang-tidy" "$cache/cppcheck"
mapfile -t keyed < <(python3 scripts/lint_keys.py "$build" "$(clang-tidy --version | tr '\n' ' ')" "${sources[@]}")
todo=() keys=()
for line in "${keyed[@]}"; do
  key=${line%% *} file=${line#* }
  if [ ! -e "$cache/clang-tidy/$key" ]; then todo+=("$file"); keys+=("$key"); fi
done

echo "wisp: clang-tidy on ${#todo[@]} of ${#sources[@]} files (the rest unchanged since they last passed)" >&2
tidy_log=$build/clang-tidy.log
: >"$tidy_log"
if [ ${#todo[@]} -gt 0 ] && ! printf '%s\n' "${todo[@]}" |
  xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet >"$tidy_log" 2>&1; then
  grep -E 'warning:|error:' -A3 "$tidy_log" | head -n 80 >&2
  echo "wisp: clang-tidy found the problems above (all of them in $tidy_log)" >&2
  exit 1
fi
for key in "${keys[@]}"; do : >"$cache/clang-tidy/$key"; done

echo "wisp: cppcheck" >&2
cppcheck_log=$build/cppcheck.log
# Reads the same compile commands, so it sees the same includes and macros.
if ! cppcheck --project="$build/compile_commands.json" --file-filter='src/*' --file-filter='apps/*' \
  --file-filter='validation/*' --file-filter='fuzz/*' --file-filter='python/src/*' \
  --enable=warning,performance,portability --inline-suppr --error-exitcode=1 --quiet -j "$(nproc)" \
  --cppcheck-build-dir="$cache/cppcheck" \
  --suppress=missingIncludeSystem --suppress='*:/usr/include/*' --std=c++20 --library=googletest >"$cppcheck_log" 2>&1; then
  head -n 60 "$cppcheck_log" >&2
  echo "wisp: cppcheck found the problems above (all of them in $cppcheck_log)" >&2
  exit 1
fi
echo "wisp: clang-tidy and cppcheck found nothing" >&2
