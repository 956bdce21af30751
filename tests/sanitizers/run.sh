#!/bin/sh
# `make test-sanitize` and `make test-tsan` (docs/DEVELOPING.md "Sanitizers"): configures BUILD
# with MODE's sanitizers, builds what CTest runs and runs it with the runtime options below. The
# runtimes write their reports to files, not to stderr, so that a report is caught even in a
# child process whose failure a test expects (the CLI's error tests): any report fails the run.
# Usage: run.sh asan|tsan BUILD_DIR JOBS
#        run.sh asan BUILD_DIR JOBS --build TARGET   only configure and build TARGET (`make fuzz`)
set -eu
usage="usage: run.sh asan|tsan BUILD_DIR JOBS [--build TARGET]"
[ $# -eq 3 ] || { [ $# -eq 5 ] && [ "$4" = --build ]; } || { echo "$usage" >&2; exit 2; }
mode=$1 build=$2 jobs=$3 only=${5:-}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)

# A list file: one entry per line, '#' starts a comment (the entry's why). Prints the entries.
entries() { sed -e 's/#.*//' -e 's/[[:space:]]*$//' -e '/^$/d' "$1"; }

case $mode in
  asan)
    # One clang build serves the suite and the fuzz targets (fuzz/): VOX_FUZZ instruments every
    # object with ASan + UBSan (no recovery) and libFuzzer's coverage counters, which cost the
    # tests little and spare CI a fifth build. Without NDEBUG and with _GLIBCXX_ASSERTIONS, so
    # Eigen's and libstdc++'s bounds checks catch an index past a size but inside an allocation.
    list=$here/asan_trimmed.txt
    config="-DVOX_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14"
    ndebug=""
    targets="all"
    select="-E"
    ;;
  tsan)
    list=$here/tsan_tests.txt
    config="-DVOX_SANITIZE=thread"
    ndebug=" -DNDEBUG"
    # The first word of each entry is the target its tests are in; only those are built.
    targets="voxface $(entries "$list" | awk '{print $1}' | sort -u | tr '\n' ' ')"
    select="-R"
    ;;
  *) echo "run.sh: unknown mode '$mode' (asan or tsan)" >&2; exit 2 ;;
esac
regex=$(entries "$list" | awk '{print $NF}' | paste -sd'|' -)

# Not what the suite tests (benchmarks), or not loadable under a sanitizer (the Python extension
# in a python3 that is not built with it): not built at all. -O1 -g1: what the sanitizers'
# authors recommend (fast enough to run; every report's stack has file:line), and less compile
# time than -O2 -g on CI's two cores. TSan keeps NDEBUG as in Release (the code users run).
# shellcheck disable=SC2086 # several words
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo $config \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1$ndebug" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1$ndebug" \
  -DVOX_BUILD_BENCHMARKS=OFF -DVOX_BUILD_PYTHON=OFF
if [ -n "$only" ]; then
  cmake --build "$build" -j "$jobs" --target "$only"
  exit 0
fi
# shellcheck disable=SC2086 # several targets
cmake --build "$build" -j "$jobs" --target $targets

logs=$(cd "$build" && pwd)/sanitizer-reports
rm -rf "$logs" && mkdir -p "$logs"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:log_path=$logs/asan"
export LSAN_OPTIONS="suppressions=$here/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$here/ubsan.supp:log_path=$logs/ubsan"
export TSAN_OPTIONS="suppressions=$here/tsan.supp:second_deadlock_stack=1:log_path=$logs/tsan"

# TSan runs only what its list names, so every entry must name at least one test of this build:
# a renamed or removed test would leave its entry matching nothing and the run passing without
# it; --no-tests=error covers an empty selection as a whole. (ASan's list only trims, and names
# tests this configuration does not build, such as the Python ones.)
if [ "$mode" = tsan ]; then
  stale=""
  while read -r re; do
    if (cd "$build" && ctest -N -R "$re") | grep -q '^Total Tests: 0$'; then stale="$stale $re"; fi
  done <<EOF_ENTRIES
$(entries "$list" | awk '{print $NF}')
EOF_ENTRIES
  [ -z "$stale" ] || { echo "run.sh: $list: no test of $build matches:$stale" >&2; exit 1; }
fi

status=0
(cd "$build" && ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 900 $select "$regex") || status=$?

if [ "$mode" = asan ]; then
  echo "test-sanitize: trimmed under ASan (tests/sanitizers/asan_trimmed.txt, each with its reason):"
  grep -v '^#' "$list" | sed -e '/^[[:space:]]*$/d' -e 's/^/  /'
  echo "  python (pytest): not built; it loads _voxface into /usr/bin/python3, which has no ASan runtime"
else
  echo "test-tsan: only the tests that run threads (tests/sanitizers/tsan_tests.txt, each with its reason):"
  grep -v '^#' "$list" | sed -e '/^[[:space:]]*$/d' -e 's/^/  /'
fi
reports=$(ls "$logs")
if [ -n "$reports" ]; then
  for r in $reports; do echo "== $logs/$r"; head -n 80 "$logs/$r"; done
  echo "run.sh: $(echo "$reports" | wc -l) sanitizer report(s) in $logs" >&2
  exit 1
fi
[ "$status" -eq 0 ] || { echo "run.sh: ctest failed in $build" >&2; exit "$status"; }
echo "run.sh: no sanitizer reports ($mode)"
