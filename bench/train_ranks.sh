#!/usr/bin/env bash
# `voxface train` on the 100 shared GRID s1 clips as `make default-model` runs it (--seed 1
# --phonetic: tracking, features with the phonetic stream and the perturbed copies, EM, the
# remap), start-up to the written model: one process, then `mpirun -np 2` and `-np 4` (4 ranks on
# a 2-core box are oversubscribed: a check of the bytes, not a speed-up) in the same run, with each
# model's md5 (they must be equal). With -v, rank 0's log gives the time to the last clip
# (tracking and features), EM's iterations, and what the MPI exchanges moved and cost
# ("MPI: ... exchanges"), for docs/scale-out.md's cost model.
# Usage: bench/train_ranks.sh VOXFACE [SHARED]
set -euo pipefail
vox=$1
shared=${2:-../shared}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mapfile -t clips < <(ls "$shared"/data/grid-s1/video/*.mpg | sort)
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "clips: ${#clips[@]}; $(mpirun --version | head -1)"
# Seconds from start to the line matching $2 in the timestamped log $1.
at() { awk -v pat="$2" 'index($0, pat) { print $1; exit }' "$1"; }
run() {
  local name=$1; shift
  local start; start=$(date +%s.%N)
  "$@" "$vox" -v train "${clips[@]}" --seed 1 --phonetic -o "$work/$name.vxf" 2>&1 |
    while IFS= read -r line; do echo "$(date +%s.%N) $line"; done > "$work/$name.log"
  local end; end=$(date +%s.%N)
  local loaded; loaded=$(awk -v n="clip ${#clips[@]}/${#clips[@]}" 'index($0, n) { print $1; exit }' "$work/$name.log")
  local iters; iters=$(grep -c "train: EM iteration" "$work/$name.log" || true)
  printf "%-9s %7.1f s total  %6.1f s to the last clip  %3d EM iterations  md5 %s\n" "$name" \
    "$(echo "$end - $start" | bc)" "$(echo "$loaded - $start" | bc)" "$iters" "$(md5sum < "$work/$name.vxf" | cut -c1-12)"
  grep "MPI:" "$work/$name.log" | cut -d' ' -f2- || true
}
run one
run two mpirun -np 2
run four mpirun --oversubscribe -np 4
cmp "$work/one.vxf" "$work/two.vxf" && cmp "$work/one.vxf" "$work/four.vxf" && echo "models: byte-identical"
