#!/usr/bin/env bash
# The suite under load: `npm test` with a CPU burner keeping one core busy
# for the whole run, as a shared CI runner or a student's laptop doing
# something else would. Passes only if every run passes.
#
#   bash scripts/test-under-load.sh [RUNS]      RUNS full runs (default 3)
#
# Each run's time and result are printed at the end, one line per run; the
# logs are target/test-under-load/run-N.log.
set -uo pipefail
source "$(dirname "$0")/toolchain.sh"
cd "$ROOT"
WMS_STEP=under-load
runs=${1:-3}
out=$ROOT/target/test-under-load
mkdir -p "$out"

burner_pid=""
stop_burner() { [ -n "$burner_pid" ] && kill "$burner_pid" 2>/dev/null; burner_pid=""; }
trap stop_burner EXIT
# One core's worth of busy work, at the same priority as the suite: a busy
# loop in a shell of its own, with nothing to print and nothing to read.
bash -c 'while :; do :; done' &
burner_pid=$!
say "a burner (pid $burner_pid) keeps one core busy for the whole run"

results=()
failures=0
for i in $(seq "$runs"); do
  say "run $i of $runs"
  t0=$(date +%s)
  if bash scripts/test.sh >"$out/run-$i.log" 2>&1; then result=passed; else result=FAILED; failures=$((failures + 1)); fi
  secs=$(($(date +%s) - t0))
  results+=("run $i: $result in $((secs / 60)) min $((secs % 60)) s")
  # The run's own table, so a failure says where without opening the log.
  sed -n '/npm test: every stage/,$p' "$out/run-$i.log" | sed 's/\x1b\[[0-9;]*m//g' | grep -v '^    ' >&2
done
stop_burner
printf '\n\033[1mnpm test with one core busy:\033[0m\n' >&2
printf '  %s\n' "${results[@]}" >&2
[ "$failures" = 0 ]
