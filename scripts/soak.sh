#!/usr/bin/env bash
# Soak test: the default scene, emitting throughout (its emitter's stop
# lifted, so that the smoke stays at about 18 000 particles), for 20 000 steps, twice. Once straight through;
# once with a checkpoint every 5 frames and a kill -9 every KILL_EVERY seconds,
# each followed by `wisp run --resume`. Then it checks that the interrupted
# run's frames are all there, byte-identical to the uninterrupted run's, that no
# half-written file is left, and that memory did not grow from one resumed
# part to the next.
#
#   bash scripts/soak.sh [--steps N] [--kill-every SECONDS] [--out DIR]
#
# Defaults: 20 000 steps, a kill every 15 s, out/soak/. On this 2-core machine
# it takes about 4 minutes; pass --kill-every 180 for kills a few minutes apart
# with a longer --steps. Exit 0 when every check passes.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=20000 kill_every=15 out=out/soak
while [ $# -gt 0 ]; do
  case $1 in
    --steps) steps=$2; shift 2 ;;
    --kill-every) kill_every=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "soak: unknown argument $1 (see the top of scripts/soak.sh)" >&2; exit 2 ;;
  esac
done
bash scripts/build.sh >/dev/null
wisp=build/wisp
rm -rf "$out"
mkdir -p "$out"
scene=$out/default_emitting.json
sed 's/"stop": 4.0/"stop": null/' scenes/default.json >"$scene"
grep -q '"stop": null' "$scene" || { echo "soak: scenes/default.json no longer has \"stop\": 4.0" >&2; exit 1; }
# About 24 steps a frame once the plume is up.
frames=$(( steps / 24 + 20 ))

# Runs wisp in the background and samples its resident memory every 0.2 s;
# prints the largest sample in kB. With a kill time, kills it -9 then.
run_sampled() {
  local kill_after=$1; shift
  "$wisp" "$@" --quiet >/dev/null 2>>"$out/soak.log" &
  local pid=$! peak=0 start=$SECONDS
  while kill -0 "$pid" 2>/dev/null; do
    local rss
    rss=$(awk '/^VmRSS/ {print $2}' "/proc/$pid/status" 2>/dev/null || echo 0)
    [ -n "$rss" ] && [ "$rss" -gt "$peak" ] && peak=$rss
    if [ "$kill_after" -gt 0 ] && [ $((SECONDS - start)) -ge "$kill_after" ]; then
      kill -9 "$pid" 2>/dev/null || true
      break
    fi
    sleep 0.2
  done
  wait "$pid" 2>/dev/null || true
  echo "$peak"
}

last_steps() { tail -n 1 "$1/stats.jsonl" | grep -o '"steps": *[0-9]*' | grep -o '[0-9]*$'; }

echo "soak: $frames frames of $scene (about $steps steps), straight through" >&2
t0=$SECONDS
whole_peak=$(run_sampled 0 run "$scene" --out "$out/whole" --frames "$frames")
whole_seconds=$((SECONDS - t0))
whole_steps=$(last_steps "$out/whole")
echo "soak: $whole_steps steps in ${whole_seconds} s, peak memory $((whole_peak / 1024)) MB" >&2

echo "soak: the same run, killed -9 every $kill_every s and resumed" >&2
t0=$SECONDS
kills=0
peaks=()
peaks+=("$(run_sampled "$kill_every" run "$scene" --out "$out/killed" --frames "$frames" --checkpoint-every 5)")
while [ "$(last_steps "$out/killed" 2>/dev/null || echo 0)" != "$whole_steps" ] ||
      [ ! -f "$out/killed/frames/$(printf 'frame_%05d.ply' "$frames")" ]; do
  kills=$((kills + 1))
  if [ "$kills" -gt 1000 ]; then echo "soak: FAILED: the killed run never finished" >&2; exit 1; fi
  peaks+=("$(run_sampled "$kill_every" run "$scene" --resume "$out/killed" --frames "$frames" --checkpoint-every 5)")
done
killed_seconds=$((SECONDS - t0))

failed=0
differ=0
for f in "$out"/whole/frames/*.ply; do
  if ! cmp -s "$f" "$out/killed/frames/$(basename "$f")"; then differ=$((differ + 1)); fi
done
count_whole=$(find "$out/whole/frames" -name '*.ply' | wc -l)
count_killed=$(find "$out/killed/frames" -name '*.ply' | wc -l)
leftovers=$(find "$out/killed" -name '*.tmp-*' | wc -l)
first_peak=${peaks[0]} last_peak=${peaks[$((${#peaks[@]} - 1))]} most=0
for p in "${peaks[@]}"; do [ "$p" -gt "$most" ] && most=$p; done

echo "soak: $kills kills; ${killed_seconds} s in all; $count_killed frames against $count_whole; $differ differ; $leftovers half-written files left"
echo "soak: peak memory per part (MB): $(for p in "${peaks[@]}"; do printf '%d ' $((p / 1024)); done)(straight through: $((whole_peak / 1024)))"
[ "$count_killed" -eq "$count_whole" ] || { echo "soak: FAILED: frame counts differ" >&2; failed=1; }
[ "$differ" -eq 0 ] || { echo "soak: FAILED: $differ frames differ from the uninterrupted run" >&2; failed=1; }
[ "$leftovers" -eq 0 ] || { echo "soak: FAILED: half-written files are left" >&2; failed=1; }
[ "$whole_steps" -ge "$steps" ] || { echo "soak: FAILED: only $whole_steps steps (wanted $steps)" >&2; failed=1; }
# Each part starts from a checkpoint, so a leak would show as parts that grow.
if [ "$most" -gt $((whole_peak * 11 / 10)) ]; then
  echo "soak: FAILED: a resumed part peaked at $((most / 1024)) MB, over 10% above the uninterrupted run" >&2
  failed=1
fi
[ "$failed" -eq 0 ] && echo "soak: passed"
exit "$failed"
