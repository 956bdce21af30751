#!/usr/bin/env bash
# What a user runs on an hour of speech: `voxface animate HOUR.wav -o x.FORMAT` for the motion
# JSON and CSV, the Live Link controls CSV and Rhubarb's TSV (issue 21: a format computes only
# the controls it writes), start-up, decoding, features, Viterbi, eq. 3 and the file included;
# against another build's CLI in the same run (these machines vary 2-3x between runs, so only the
# ratio within one run means much). The hour is the shared GRID s1 audio (297.8 s) twelve times
# over, 16 kHz mono WAV. One core (taskset -c 0); each figure is the best of RUNS runs, with the
# peak memory (RSS) of that run. A CLI without `animate -o x.tsv` (before issue 21) is timed with
# `lipsync -o x.tsv`, which wrote the same bytes. FLAGS adds flags to every animate, e.g.
# FLAGS=--no-phonetic for the acoustic path (the default model's phonetic stream decodes the whole
# hour with pocketsphinx at 30-55x real time, which dominates everything else).
# CORES=all runs on every core instead of one (the CLI writes its text on a second thread).
# Usage: [FLAGS=...] [CORES=all] bench/export_hour.sh NEW_CLI [OLD_CLI] [RUNS]
set -euo pipefail
new=$1
old=${2:-}
runs=${3:-2}
read -r -a flags <<<"${FLAGS:-}"
pin=(taskset -c 0)
[ "${CORES:-}" = all ] && pin=()
. "$(dirname "$0")/grid_hour.sh"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "audio: $(soxi -D "$work/hour.wav") s; flags: ${flags[*]:-(none)}; cores: ${CORES:-one (taskset -c 0)}"

# Best wall time of $runs runs, and that run's peak RSS in MB: "seconds MB".
best() {
  local b="1e9 0"
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %M" -o "$work/time.txt" ${pin[@]+"${pin[@]}"} "$@" > /dev/null 2>&1
    b=$(echo "$(cat "$work/time.txt") $b" | awk '{ if ($1 < $3) print $1, int($2 / 1024); else print $3, $4 }')
  done
  echo "$b"
}

has_tsv() { "$1" animate --help 2>&1 | grep -q 'rhubarb.json'; }

printf "%-14s %18s %18s %8s\n" format "new s (MB)" "old s (MB)" "new/old"
for ext in json csv controls.csv tsv; do
  n=$(best "$new" -q animate "$work/hour.wav" ${flags[@]+"${flags[@]}"} -o "$work/new.$ext")
  o="- -"
  if [ -n "$old" ]; then
    if [ "$ext" = tsv ] && ! has_tsv "$old"; then
      o=$(best "$old" -q lipsync "$work/hour.wav" ${flags[@]+"${flags[@]}"} -o "$work/old.$ext")
    else
      o=$(best "$old" -q animate "$work/hour.wav" ${flags[@]+"${flags[@]}"} -o "$work/old.$ext")
    fi
    cmp -s "$work/new.$ext" "$work/old.$ext" || echo "export_hour: the two CLIs wrote different $ext files (the JSONs' mouth_cues moved after the frames in issue 24)" >&2
  fi
  read -r ns nm <<<"$n"
  read -r os om <<<"$o"
  ratio=$( [ "$os" = "-" ] && echo "-" || awk -v a="$ns" -v b="$os" 'BEGIN { printf "%.2f", a / b }')
  printf "%-14s %10s (%5s) %10s (%5s) %8s\n" "$ext" "$ns" "$nm" "$os" "$om" "$ratio"
done
