#!/usr/bin/env bash
# Batch lip sync against one long file (issue 26): `voxface lipsync --batch LIST -o DIR` over
# 1,000 files (the 100 shared GRID s1 clips' audio, ten copies each, 16 kHz mono WAV), three of
# them damaged, against `voxface lipsync LONG.wav` on all 1,000 joined into one file of the same
# length, in the same run, start-up included, the default model (its phonetic stream). Throughput
# is seconds of speech per second of wall time; the batch's counts only the 997 files it could
# read. Then the batch again under `mpirun -np 2` (one thread each), if Open MPI is installed.
# Usage: bench/batch_lipsync.sh VOXFACE [SHARED]
set -euo pipefail
vox=$1
shared=${2:-../shared}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mkdir -p "$work/in"
for f in $(ls "$shared"/data/grid-s1/video/*.mpg | sort); do
  ffmpeg -loglevel error -y -i "$f" -ac 1 -ar 16000 "$work/$(basename "$f" .mpg).wav"
done
for copy in $(seq 0 9); do
  for f in "$work"/*.wav; do cp "$f" "$work/in/c${copy}_$(basename "$f")"; done
done
sox $(ls "$work"/in/*.wav) "$work/long.wav"
# Three damaged among them: random bytes, an empty file, a header cut short.
files=($(ls "$work"/in/*.wav))
total=$(soxi -D "$work/long.wav")
lost=0
for k in 100 500 900; do lost=$(echo "$lost + $(soxi -D "${files[$k]}")" | bc); done
good=$(echo "$total - $lost" | bc)
head -c 5000 /dev/urandom > "${files[100]}"
: > "${files[500]}"
head -c 300 "$work/long.wav" > "${files[900]}"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "files: ${#files[@]} ($total s; $good s readable); long file: $total s"
secs() { local s; s=$(date +%s.%N); "$@" > /dev/null 2>"$work/err.txt" || true; echo "$(date +%s.%N) - $s" | bc; }
long=$(secs "$vox" -q lipsync "$work/long.wav" -o "$work/long.tsv")
batch=$(secs "$vox" -q lipsync --batch "$work/in" -o "$work/out")
written=$(ls "$work/out" | wc -l)
errors=$(grep -c "^voxface: error:" "$work/err.txt" || true)
lt=$(echo "$total / $long" | bc -l)
bt=$(echo "$good / $batch" | bc -l)
printf "long file: %6.1f s, %5.1fx real time\n" "$long" "$lt"
printf "batch:     %6.1f s, %5.1fx real time, %d written, %d reported; %.2f of the long file's throughput\n" \
  "$batch" "$bt" "$written" "$errors" "$(echo "$bt / $lt" | bc -l)"
if command -v mpirun >/dev/null; then
  ranks=$(secs mpirun -np 2 "$vox" -q lipsync --batch "$work/in" -o "$work/ranks")
  rt=$(echo "$good / $ranks" | bc -l)
  printf "2 ranks:   %6.1f s, %5.1fx real time, %d written; %.2f of the long file's throughput\n" \
    "$ranks" "$rt" "$(ls "$work/ranks" | wc -l)" "$(echo "$rt / $lt" | bc -l)"
  diff -rq "$work/out" "$work/ranks" > /dev/null && echo "ranks: the same files"
fi
