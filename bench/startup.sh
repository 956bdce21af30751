#!/usr/bin/env bash
# What a command costs before it does any work: the shared libraries `voxface` loads and the
# wall time of `voxface version` and of `voxface lipsync` on a 3-s clip (start-up included),
# mean of N runs each, one core (taskset -c 0), two rounds, against an OLD CLI (e.g. one built
# before src/video/png.h and the dlopen of libavdevice) in the same run, so that the ratio is
# measured on one machine at one moment. Results: RESULTS.md "Start-up".
# Usage: bench/startup.sh NEW_CLI OLD_CLI [N] [SHARED]
set -euo pipefail
new=$1 old=$2
n=${3:-40}
shared=${4:-../shared}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
clip=$(ls "$shared"/data/grid-s1/video/*.mpg | sort | head -1)
ffmpeg -loglevel error -y -i "$clip" -ac 1 -ar 16000 "$work/clip.wav"

# mean wall seconds of N runs of the command
mean() {
  local start end
  start=$(date +%s.%N)
  for _ in $(seq "$n"); do taskset -c 0 "$@" >/dev/null 2>&1; done
  end=$(date +%s.%N)
  echo "scale=3; ($end - $start) / $n" | bc
}
libs() { ldd "$1" | wc -l; }  # as docs/DEVELOPING.md counts them

printf '| CLI | libraries | `version` (s) | `lipsync` 3-s clip (s) |\n|---|---|---|---|\n'
for round in 1 2; do
  for cli in "$new" "$old"; do
    v=$(mean "$cli" version)
    l=$(mean "$cli" lipsync "$work/clip.wav" -o "$work/$round.tsv")
    echo "| $cli (round $round) | $(libs "$cli") | $v | $l |"
  done
done
