#!/usr/bin/env bash
# What a live user runs (issue 24): `voxface live` on the shared GRID s1 audio, start-up included,
# one core (taskset -c 0): a real-time stream's CPU share (--realtime, 20 s), as fast as it goes
# on a minute and on an hour (x real time, peak RSS at each: flat memory), and offline `animate
# --no-phonetic` on the same hour in the same run (these machines vary 2-3x between runs); then
# bench/live_latency's end-to-end look-ahead at 16 and 48 kHz.
# Usage: bench/live_speed.sh BUILD_DIR
set -euo pipefail
build=${1:-build}
cli=$build/bin/voxface
. "$(dirname "$0")/grid_hour.sh"
sox "$work/hour.wav" "$work/min.wav" trim 0 60
sox "$work/hour.wav" "$work/s20.wav" trim 0 20
sox "$work/hour.wav" -r 48000 -c 2 "$work/s20_48k.wav"  trim 0 20
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
hour=$(soxi -D "$work/hour.wav")
# "wall user sys MB" of one run.
run() { /usr/bin/time -f "%e %U %S %M" taskset -c 0 "$@" 2>&1 >/dev/null | tail -1; }
read -r w u s m <<<"$(run "$cli" -q live --realtime --input "$work/s20.wav" -o "$work/rt.jsonl")"
echo "live --realtime, 20 s: $w s wall, $(echo "$u + $s" | bc) s CPU: $(echo "scale=1; 100 * ($u + $s) / $w" | bc) % of a core, $((m / 1024)) MB"
read -r w u s m <<<"$(run "$cli" -q live --input "$work/min.wav" -o "$work/min.jsonl")"
echo "live, a minute: $w s, $(echo "scale=0; 60 / $w" | bc)x real time, peak $((m / 1024)) MB"
read -r w u s m <<<"$(run "$cli" -q live --input "$work/hour.wav" -o "$work/hour.jsonl")"
echo "live, the hour ($hour s): $w s, $(echo "scale=0; $hour / $w" | bc)x real time, peak $((m / 1024)) MB, $(($(stat -c %s "$work/hour.jsonl") / 1048576)) MB of JSON lines"
read -r w u s m <<<"$(run "$cli" -q animate "$work/hour.wav" --no-phonetic -o "$work/hour.json")"
echo "animate --no-phonetic, the hour: $w s, $(echo "scale=0; $hour / $w" | bc)x real time, peak $((m / 1024)) MB"
"$build/bin/live_latency" "$work/s20.wav" 1
"$build/bin/live_latency" "$work/s20_48k.wav" 1
"$build/bin/live_latency" "$work/s20.wav" 0
