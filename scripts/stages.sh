# The stage runner of scripts/test.sh and scripts/test-quick.sh. Source it.
# Every stage runs, whatever failed before it, unless it needs a stage that
# failed (then it is skipped, saying which); each one's output goes to the
# terminal and to target/test-logs/<stage>.log. `summary` prints one table
# (stage, passed, failed, skipped and why, time, cores busy), the time per
# spec file of the browser suites, and returns non-zero if anything failed.
#
#   stage NAME KIND [--needs A,B] -- COMMAND...
#   stage_bg NAME KIND [--needs A,B] -- COMMAND...
#   skip NAME "why"
#   summary
#
# stage_bg runs its stage beside the ones that follow, its output to its log
# only; background stages run one after another, in the order given, and
# `summary` waits for them and prints their logs. It is for stages that mostly
# wait (a notebook server, a kernel) rather than compute. None may need one.
#
# KIND says how the stage's tests are counted: cargo (cargo test and
# wasm-pack test: "test result:" lines), node (node --test), pytest, report
# (the command writes JSON counts to $WMS_STAGE_REPORT: Playwright's
# tests/timing-reporter.mjs and the engines' runner), or check (one check,
# passed or failed: fmt, clippy, tsc, a build).
# shellcheck shell=bash

STAGE_LOGS=$ROOT/target/test-logs
rm -rf "$STAGE_LOGS"
mkdir -p "$STAGE_LOGS"
STAGE_ROWS=()
declare -A STAGE_FAILED=()
STAGE_T0=$(date +%s)

# Counts "passed failed skipped" from a stage's log, by kind.
stage_counts() { # kind log report rc
  local kind=$1 log=$2 report=$3 rc=$4
  case $kind in
    cargo)
      sed 's/\x1b\[[0-9;]*m//g' "$log" | awk '/^test result:/ {
        for (i = 1; i <= NF; i++) { if ($(i+1) ~ /^passed/) p += $i; if ($(i+1) ~ /^failed/) f += $i; if ($(i+1) ~ /^ignored/) s += $i }
      } END { print p+0, f+0, s+0 }' ;;
    node)
      awk '/^# pass / { p += $3 } /^# fail / { f += $3 } /^# (skipped|todo) / { s += $3 } END { print p+0, f+0, s+0 }' "$log" ;;
    pytest)
      sed 's/\x1b\[[0-9;]*m//g' "$log" | awk '/ (passed|failed|skipped|error)/ && /in [0-9.]+s/ {
        for (i = 1; i <= NF; i++) { if ($(i+1) ~ /^passed/) p = $i; if ($(i+1) ~ /^(failed|errors?)/) f += $i; if ($(i+1) ~ /^skipped/) s = $i }
      } END { print p+0, f+0, s+0 }' ;;
    report)
      if [ -s "$report" ]; then
        node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); console.log(r.passed, r.failed, r.skipped)' "$report"
      else
        echo "0 0 0"
      fi ;;
    check) if [ "$rc" = 0 ]; then echo "1 0 0"; else echo "0 1 0"; fi ;;
  esac
}

# The machine's busy CPU time so far, in clock ticks (all cores, from /proc/stat):
# a stage's share of it over its wall time says how much it used the cores.
busy_ticks() { awk '/^cpu / { print $2 + $3 + $4 + $7 + $8; exit }' /proc/stat 2>/dev/null || echo 0; }

stage() {
  local name=$1 kind=$2 needs="" dep
  shift 2
  if [ "${1:-}" = --needs ]; then needs=$2; shift 2; fi
  [ "${1:-}" = -- ] && shift
  for dep in ${needs//,/ }; do
    if [ -n "${STAGE_FAILED[$dep]:-}" ]; then
      skip "$name" "needs $dep, which failed"
      STAGE_FAILED[$name]=skipped
      return 0
    fi
  done
  local log=$STAGE_LOGS/$name.log report=$STAGE_LOGS/$name.json t0 c0 rc=0 counts note="" secs cores
  t0=$(date +%s)
  c0=$(busy_ticks)
  printf '\n\033[1;34m── %s\033[0m\n' "$name" >&2
  # A subshell with errexit: a stage stops at its own first failure, the run
  # does not. (Not `( … ) || rc=$?`: bash ignores errexit inside the left of ||.)
  (set -euo pipefail; export WMS_STAGE_REPORT=$report; "$@") 2>&1 | tee "$log"
  rc=${PIPESTATUS[0]}
  counts=$(stage_counts "$kind" "$log" "$report" "$rc")
  read -r p f s <<<"$counts"
  # A command that fails without a failing test (a crash, a timeout, a build error) is a failure too.
  if [ "$rc" != 0 ] && [ "$f" = 0 ]; then f=1; note="exit $rc"; fi
  [ "$rc" != 0 ] && STAGE_FAILED[$name]=1
  if [ "$kind" = report ] && [ -s "$report" ]; then
    note=${note:+$note; }$(node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")); console.log((r.skips ?? []).join("; "))' "$report")
  fi
  secs=$(($(date +%s) - t0))
  # Cores busy on average (the whole machine's, so other load counts too).
  cores=$(awk -v c="$(($(busy_ticks) - c0))" -v s="$secs" -v hz="$(getconf CLK_TCK)" 'BEGIN { printf "%.1f", (s > 0 ? c / hz / s : 0) }')
  STAGE_ROWS+=("$name|$p|$f|$s|$secs|$cores|${note%; }")
}

STAGE_BG=()
STAGE_BG_PID=""
stage_bg() {
  local name=$1 prev=$STAGE_BG_PID
  STAGE_BG+=("$name")
  printf '\n\033[1;34m── %s\033[0m in the background (its log at the end)\n' "$name" >&2
  (
    [ -n "$prev" ] && while kill -0 "$prev" 2>/dev/null; do sleep 0.5; done
    stage "$@" >/dev/null 2>&1
    printf '%s\n' "${STAGE_ROWS[-1]}" >"$STAGE_LOGS/$name.row"
  ) &
  STAGE_BG_PID=$!
}

# Waits for the background stages; prints each one's log and adds its row.
wait_bg() {
  local name row
  [ ${#STAGE_BG[@]} = 0 ] && return 0
  printf '\n\033[1;34m── waiting for the background stages (%s)\033[0m\n' "${STAGE_BG[*]}" >&2
  wait
  for name in "${STAGE_BG[@]}"; do
    printf '\n\033[1;34m── %s\033[0m (ran in the background)\n' "$name" >&2
    cat "$STAGE_LOGS/$name.log" >&2 2>/dev/null || true
    if row=$(cat "$STAGE_LOGS/$name.row" 2>/dev/null); then
      IFS='|' read -r _ p f s secs cores note <<<"$row"
      STAGE_ROWS+=("$name|$p|$f|$s|$secs|$cores|${note:+$note; }in the background")
    else
      STAGE_ROWS+=("$name|0|1|0|0|-|the background stage left no result")
    fi
  done
  STAGE_BG=()
}

skip() { # name why
  printf '\n\033[1;33m── %s skipped:\033[0m %s\n' "$1" "$2" >&2
  STAGE_ROWS+=("$1|0|0|all|0|-|$2")
}

summary() {
  local row name p f s secs cores note total_f=0 width=8
  wait_bg
  for row in "${STAGE_ROWS[@]}"; do name=${row%%|*}; [ ${#name} -gt $width ] && width=${#name}; done
  {
    printf '\n\033[1m%s: every stage (logs in target/test-logs/)\033[0m\n' "${STAGE_RUN:-npm test}"
    printf "  %-${width}s  %6s  %6s  %7s  %6s  %5s  %s\n" stage passed failed skipped time cores "skipped because / note"
    for row in "${STAGE_ROWS[@]}"; do
      IFS='|' read -r name p f s secs cores note <<<"$row"
      [ "$f" != 0 ] && total_f=$((total_f + 1))
      printf "  %-${width}s  %6s  %6s  %7s  %4d s  %5s  %s\n" "$name" "$p" "$f" "$s" "$secs" "$cores" "$note"
    done
    printf "  %-${width}s  %38s\n" total "$(($(date +%s) - STAGE_T0)) s"
    local report
    for report in "$STAGE_LOGS"/*.json; do
      [ -s "$report" ] || continue
      printf '\n  %s, time per file (sum of its tests):\n' "$(basename "$report" .json)"
      node -e 'const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
        for (const [f, n, s] of r.files ?? []) console.log(`    ${f.padEnd(44)} ${String(n).padStart(4)} tests ${s.toFixed(1).padStart(7)} s`)' "$report"
    done
    if [ "$total_f" != 0 ]; then
      printf '\n\033[1;31m%d stage(s) failed\033[0m (their logs: target/test-logs/)\n' "$total_f"
    else
      printf '\n\033[1;32mevery stage passed\033[0m\n'
    fi
  } >&2
  [ "$total_f" = 0 ]
}
