#!/usr/bin/env bash
# `voxface train` on the 100 shared GRID s1 clips as `make default-model` runs it (--seed 1
# --phonetic: tracking, features with the phonetic stream and the perturbed copies, EM, the
# remap), start-up to the written model, quiet (-q: a log read line by line costs a core's share
# of its own): one process, then `mpirun -np 2` and `-np 4` (4 ranks on a 2-core box are
# oversubscribed: a check of the bytes, not a speed-up) in the same run, with each model's md5
# (they must be equal). Then `mpirun -np 2` once more with -v, for what the MPI exchanges moved
# and cost ("MPI: ... exchanges"), docs/scale-out.md's cost model.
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
run() {
  local name=$1; shift
  /usr/bin/time -f "%e" -o "$work/$name.time" "$@" "$vox" -q train "${clips[@]}" --seed 1 --phonetic -o "$work/$name.vxf"
  printf "%-6s %6.1f s  md5 %s\n" "$name" "$(cat "$work/$name.time")" "$(md5sum < "$work/$name.vxf" | cut -c1-12)"
}
run one
run two mpirun -np 2
run four mpirun --oversubscribe -np 4
echo "speed-up at 2 ranks: $(echo "$(cat "$work/one.time") / $(cat "$work/two.time")" | bc -l | cut -c1-4)x"
cmp "$work/one.vxf" "$work/two.vxf" && cmp "$work/one.vxf" "$work/four.vxf" && echo "models: byte-identical"
mpirun -np 2 "$vox" -v train "${clips[@]}" --seed 1 --phonetic -o "$work/v.vxf" > "$work/v.log" 2>&1
grep "MPI:" "$work/v.log"
