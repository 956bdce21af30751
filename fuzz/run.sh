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
    -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 -malloc_limit_mb=512 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/" "${extra[@]}" "$work/corpus" \
    >"$work/log" 2>&1
  echo "$? $((SECONDS - start))" >"$work/status"
}
export -f run_one

for t in "${targets[@]}"; do
  [ -x "$build/fuzz/$t" ] || { echo "fuzz-run: $build/fuzz/$t not built (make fuzz)"; exit 2; }
done
start=$SECONDS
printf '%s\n' "${targets[@]}" | xargs -P 2 -I{} bash -c 'run_one "$@"' _ {} "$seconds" "$root" "$build"

failed=0
printf '%-22s %12s %9s %7s  %s\n' target executions exec/s seconds problems
for t in "${targets[@]}"; do
  work="$build/fuzz-run/$t"
  read -r rc took <"$work/status"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$work/log" | tail -1)
  problems=$(find "$work/artifacts" -type f | wc -l)
  verdict=$([ "$rc" -eq 0 ] && [ "$problems" -eq 0 ] && echo ok || echo "FAILED (rc $rc; see $work/log)")
  [ "$verdict" = ok ] || failed=1
  printf '%-22s %12s %9s %7s  %s %s\n' "$t" "${execs:-?}" "${rate:-?}" "$took" "$problems" "$verdict"
  for a in "$work"/artifacts/*; do [ -e "$a" ] && echo "    $a"; done
done
echo "fuzz-run: ${#targets[@]} targets, $seconds s each, $((SECONDS - start)) s wall"
exit $failed
