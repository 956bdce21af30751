#!/usr/bin/env bash
# What a user runs, timed against FFmpeg on the same file: `voxface track VIDEO -o t.csv` on a
# minute of video (20 shared GRID clips joined with FFmpeg's concat demuxer: 1500 frames, the
# face jumps at every join and must be found again), every pass, model loading, initialisation
# and decoding included; against `ffmpeg -threads 1 -i VIDEO -an -f null -` on one core. One
# core: both pinned with taskset to CPU 0; two threads: the tracker with --threads 2 on CPUs
# 0-1 (wall clock). Each figure is the best of RUNS runs (these VMs' neighbours add noise).
# Prints frames/s and the tracker's speed as a fraction of FFmpeg's, and the tracker's own
# breakdown (-v: model load, fits, detection, smoothing).
# Usage: bench/track_speed.sh [BUILD_DIR] [TRACKER] [RUNS]
set -euo pipefail
build=${1:-build}
tracker=${2:-dlib}
runs=${3:-3}
shared=${SHARED:-../shared}
bin="$build/bin/voxface"
[ -x "$bin" ] || { echo "track_speed: $bin not built" >&2; exit 1; }
[ -d "$shared/data/grid-s1/video" ] || { echo "track_speed: $shared/data/grid-s1/video not found (set SHARED=...)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
ls "$shared"/data/grid-s1/video/*.mpg | sort | head -20 | while read -r f; do echo "file '$(realpath "$f")'"; done > "$work/list.txt"
ffmpeg -hide_banner -loglevel error -f concat -safe 0 -i "$work/list.txt" -c copy "$work/minute.mpg"
frames=$(ffprobe -v error -count_frames -select_streams v -show_entries stream=nb_read_frames -of csv=p=0 "$work/minute.mpg")

# Best wall time of $runs runs of a command, in seconds.
best() {
  local b=""
  for _ in $(seq "$runs"); do
    local s e
    s=$(date +%s.%N)
    "$@" > /dev/null 2>&1
    e=$(date +%s.%N)
    b=$(echo "$s $e ${b:-1e9}" | awk '{d = $2 - $1; print (d < $3 ? d : $3)}')
  done
  echo "$b"
}
ff=$(best taskset -c 0 ffmpeg -hide_banner -loglevel error -threads 1 -i "$work/minute.mpg" -an -f null -)
one=$(best taskset -c 0 "$bin" -q track "$work/minute.mpg" --tracker "$tracker" --threads 1 -o "$work/t1.csv")
two=$(best taskset -c 0-1 "$bin" -q track "$work/minute.mpg" --tracker "$tracker" --threads 2 -o "$work/t2.csv")
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "video: $frames frames (20 GRID clips joined), tracker $tracker, best of $runs runs"
awk -v n="$frames" -v ff="$ff" -v one="$one" -v two="$two" 'BEGIN {
  printf "ffmpeg -threads 1 decode, 1 core: %.3f s = %.0f frames/s\n", ff, n / ff
  printf "voxface track, 1 core:            %.3f s = %.0f frames/s = 1/%.1f of ffmpeg (target 1/25)\n", one, n / one, one / ff
  printf "voxface track, 2 threads:         %.3f s = %.0f frames/s = 1/%.1f of ffmpeg (target 1/15)\n", two, n / two, two / ff
}'
cmp -s "$work/t1.csv" "$work/t2.csv" && echo "1 and 2 threads wrote identical tracks" || echo "WARNING: 1 and 2 threads differ"
echo "breakdown (one run, 1 core, -v):"
taskset -c 0 "$bin" -v track "$work/minute.mpg" --tracker "$tracker" --threads 1 -o "$work/t1.csv" 2>&1 | grep -E "loaded|fits|frames \(" | sed 's/^/  /'
