#!/usr/bin/env bash
# `make fuzz-run SECONDS=N`: runs every fuzz target for N seconds, two at a time (CI has two
# cores), each on a scratch copy of its seed corpus under BUILD/fuzz-run/<target>/ (the committed
# corpus never grows by itself; copy a new input in by hand when it is worth keeping). Prints per
# target the executions, executions per second and problems found, and exits non-zero when any
# target crashed, leaked, timed out (> 1 s on one input) or ran out of memory; the input that did
# it is left in BUILD/fuzz-run/<target>/artifacts/.
#
# Usage: fuzz/run.sh BUILD SECONDS [TARGET...]   (default: every fuzz/fuzz_*.cpp)
# RUNS=N also stops each target after N inputs (the acceptance runs: RUNS=1000000 SECONDS=1800).
# TIMEOUT=S kills an input after S seconds (default 1). libFuzzer times inputs by the wall clock,
# so on a machine busy with other work a 20 ms input can be stalled past 1 s; long runs on a
# shared machine use TIMEOUT=5, and every input slower than 1 s (a slow-unit artifact) is replayed
# afterwards: one that is still slower than 1 s alone fails the run like a timeout.
# Two floors make a target that fuzzes nothing fail instead of passing: at least MIN_EXECS_PER_S
# (default 5) inputs per second of its run (at 60 s: 300), or RUNS when that is smaller, for one
# that dies at start-up or stalls; and at least MIN_COVERAGE (default 100) code edges covered at
# the end, for one whose prefilter rejects every input before the parser (a few edges). Measured
# at 40-60 s: 22-66 executions a second for the slowest targets on a machine loaded four deep,
# 170-1300 on CI's two cores; 305 edges for the smallest parser (fuzz_audio_raw), 6347 for the
# largest.
set -uo pipefail
build=${1:?usage: fuzz/run.sh BUILD SECONDS [TARGET...]}
seconds=${2:?usage: fuzz/run.sh BUILD SECONDS [TARGET...]}
shift 2
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
if (($#)); then
  targets=("$@")
else
  targets=()
  for f in "$root"/fuzz/fuzz_*.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi

# One target: libFuzzer's limits are the issue's (1 s an input, 2 GiB resident); one allocation
# above 512 MiB from an input of a few KiB is itself a bug (a size taken from the file).
run_one() {
  local target=$1 seconds=$2 root=$3 build=$4
  local work="$build/fuzz-run/$target"
  rm -rf "$work" && mkdir -p "$work/corpus" "$work/artifacts"
  [ -d "$root/fuzz/corpus/$target" ] && cp -R "$root/fuzz/corpus/$target/." "$work/corpus/"
  local extra=()
  [ -f "$root/fuzz/dict/$target.dict" ] && extra+=("-dict=$root/fuzz/dict/$target.dict")
  [ -n "${RUNS:-}" ] && extra+=("-runs=$RUNS")
  local start=$SECONDS
  UBSAN_OPTIONS=print_stacktrace=1 nice -n 10 "$build/fuzz/$target" \
    -max_total_time="$seconds" -timeout="${TIMEOUT:-1}" -report_slow_units=1 \
    -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1 -artifact_prefix="$work/artifacts/" "${extra[@]}" "$work/corpus" \
    >"$work/log" 2>&1
  echo "$? $((SECONDS - start))" >"$work/status"
}
export -f run_one

for t in "${targets[@]}"; do
  [ -x "$build/fuzz/$t" ] || { echo "fuzz-run: $build/fuzz/$t not built (make fuzz)"; exit 2; }
done
min_rate=${MIN_EXECS_PER_S:-5}
min_cov=${MIN_COVERAGE:-100}
min_execs=$((min_rate * seconds))
[ -n "${RUNS:-}" ] && [ "$RUNS" -lt "$min_execs" ] && min_execs=$RUNS
start=$SECONDS
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one "$@"' _ {} "$seconds" "$root" "$build"

failed=0
printf '%-22s %12s %9s %7s %6s  %s\n' target executions exec/s seconds edges problems
for t in "${targets[@]}"; do
  work="$build/fuzz-run/$t"
  read -r rc took <"$work/status"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  problems=$(find "$work/artifacts" -type f ! -name 'slow-unit-*' | wc -l)
  notes=()
  for a in "$work"/artifacts/slow-unit-* "$work"/artifacts/timeout-*; do
    [ -e "$a" ] || continue
    # The best of three replays: the input's own time, not the machine's load at the time.
    ms=$(for _ in 1 2 3; do "$build/fuzz/$t" -runs=1 -timeout=10 "$a" 2>&1 | sed -n 's/^Executed .* in \([0-9]*\) ms$/\1/p'; done | sort -n | head -1)
    if [[ "$a" == */timeout-* ]]; then
      notes+=("$(basename "$a") replays in ${ms:-?} ms (a timeout fails the run either way)")
    elif [ "${ms:-99999}" -ge 1000 ]; then
      problems=$((problems + 1))
      notes+=("$a: replays in ${ms:-?} ms")
    else
      notes+=("slow only under load (replays in $ms ms): $a")
    fi
  done
  # libFuzzer's last status line ("#N DONE cov: C ft: ..."): the edges covered at the end.
  cov=$(sed -n 's/^#[0-9]*[[:space:]]*DONE[[:space:]]*cov: \([0-9]*\).*/\1/p' "$work/log" | tail -1)
  if [ "${execs:-0}" -lt "$min_execs" ]; then
    problems=$((problems + 1))
    notes+=("${execs:-no} executions: under the minimum of $min_execs ($min_rate a second of $seconds s; MIN_EXECS_PER_S)")
  fi
  if [ "${cov:-0}" -lt "$min_cov" ]; then
    problems=$((problems + 1))
    notes+=("${cov:-no} edges covered: under the minimum of $min_cov (MIN_COVERAGE): does it reject every input?")
  fi
  verdict=$([ "$rc" -eq 0 ] && [ "$problems" -eq 0 ] && echo ok || echo "FAILED (rc $rc; see $work/log)")
  [ "$verdict" = ok ] || failed=1
  printf '%-22s %12s %9s %7s %6s  %s %s\n' "$t" "${execs:-?}" "${rate:-?}" "$took" "${cov:-?}" "$problems" "$verdict"
  for a in "$work"/artifacts/*; do [ -e "$a" ] && [[ "$a" != */slow-unit-* ]] && echo "    $a"; done
  for n in "${notes[@]}"; do echo "    $n"; done
done
echo "fuzz-run: ${#targets[@]} targets, $seconds s each (floors: $min_execs executions, $min_cov edges), $((SECONDS - start)) s wall"
exit $failed
