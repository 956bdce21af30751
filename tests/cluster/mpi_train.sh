#!/bin/sh
# `voxface train` under mpirun on the 100 shared GRID clips (issue 26): the model is byte-identical
# on 1 (no mpirun), 2 and 4 ranks; a rank killed mid-EM fails the job with mpirun's message and no
# model; the same command with --checkpoint then resumes (no clip tracked again) and writes the
# uninterrupted model; another job's checkpoint is refused.
# Usage: mpi_train.sh VOXFACE SHARED OUT. Exit 77 (skipped) without mpirun or ../shared.
set -u
vox=$1 shared=$2 out=$3
command -v mpirun >/dev/null || { echo "mpirun not installed (openmpi-bin): skipped"; exit 77; }
[ -d "$shared/data/grid-s1/video" ] || { echo "../shared not present: skipped"; exit 77; }
rm -rf "$out" && mkdir -p "$out" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
clips=$(ls "$shared"/data/grid-s1/video/*.mpg | sort)
fail() { echo "FAIL: $*"; exit 1; }

"$vox" -q train $clips -o "$out/one.vxf" || fail "train on one process"
mpirun -np 2 "$vox" train $clips -o "$out/two.vxf" > "$out/two.log" 2>&1 || { cat "$out/two.log"; fail "train on 2 ranks"; }
grep -q "train: training on 2 ranks" "$out/two.log" || fail "no 'training on 2 ranks' line"
cmp "$out/one.vxf" "$out/two.vxf" || fail "2 ranks trained another model"
# Exchanges in rounds of 64 kB (1 GiB in a real job): the clips' gather takes hundreds of them.
VOXFACE_MPI_ROUND_BYTES=65536 mpirun --oversubscribe -x VOXFACE_MPI_ROUND_BYTES -np 4 "$vox" -q train $clips \
  -o "$out/four.vxf" || fail "train on 4 ranks"
cmp "$out/one.vxf" "$out/four.vxf" || fail "4 ranks trained another model"
echo "1, 2 and 4 ranks: $(md5sum < "$out/one.vxf")"

# Kill rank 1 as soon as EM has saved its first iteration.
ck="$out/checkpoint"
mpirun -np 2 "$vox" -q train $clips --checkpoint "$ck" -o "$out/killed.vxf" > "$out/killed.log" 2>&1 &
job=$!
i=0
while [ ! -f "$ck/em.bin" ] && [ $i -lt 3000 ]; do sleep 0.05; i=$((i + 1)); done
[ -f "$ck/em.bin" ] || fail "EM never saved a checkpoint"
killed=""
for p in $(pgrep -f "$vox -q train"); do
  if tr '\0' '\n' < /proc/$p/environ 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=1"; then kill -9 "$p" && killed=$p; fi
done
[ -n "$killed" ] || fail "no rank 1 to kill"
wait $job
rc=$?
cat "$out/killed.log"
[ $rc -ne 0 ] || fail "the job with a killed rank exited 0"
grep -q "rank 1 .*exited on signal 9" "$out/killed.log" || fail "no message naming the killed rank"
[ ! -e "$out/killed.vxf" ] || fail "a model was written by the failed job"
ls "$out" | grep -q "killed.vxf.tmp" && fail "a half-written model was left"

mpirun -np 2 "$vox" train $clips --checkpoint "$ck" -o "$out/killed.vxf" > "$out/resumed.log" 2>&1 ||
  { cat "$out/resumed.log"; fail "the resumed job failed"; }
grep -q "100 clips from $ck (tracked by an earlier run)" "$out/resumed.log" || fail "the resumed job tracked again"
grep -q "resuming EM at iteration" "$out/resumed.log" || fail "the resumed job did not resume EM"
grep "resuming EM" "$out/resumed.log"
cmp "$out/one.vxf" "$out/killed.vxf" || fail "the resumed job trained another model"

"$vox" -q train $clips --seed 2 --checkpoint "$ck" -o "$out/other.vxf" 2> "$out/other.log" && fail "another job used the checkpoint"
grep -q "holds another job" "$out/other.log" || { cat "$out/other.log"; fail "no message for another job's checkpoint"; }
[ ! -e "$out/other.vxf" ] || fail "a model was written from another job's checkpoint"
echo "killed rank: exit $rc, no model; resumed: the uninterrupted model; another job's checkpoint refused"
