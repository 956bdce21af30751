#!/bin/sh
# `voxface lipsync|animate --batch LIST -o DIR` (issue 26) on speech espeak-ng says and three
# damaged files: every good input written, each bad one reported by name, a summary, exit 1;
# --resume rewrites nothing and makes what is missing; under mpirun (if installed) 2 ranks write
# the same files; usage mistakes are usage errors.
# Usage: batch.sh VOXFACE OUT [WITH_MPI: 1 when built with MPI]. Exit 77 (skipped) without espeak-ng.
set -u
vox=$1 out=$2 with_mpi=${3:-0}
command -v espeak-ng >/dev/null || { echo "espeak-ng not installed: skipped"; exit 77; }
rm -rf "$out" && mkdir -p "$out/in" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
n=0
for words in "place blue at F two now" "set green by seven please" "bin red in Q nine soon" "lay white with P four again" \
              "put blue at A one now" "set red by Z eight please" "bin green in C three soon" "lay blue with L five again"; do
  n=$((n + 1))
  espeak-ng -w "$out/in/line$n.wav" "$words" || fail "espeak-ng"
done
head -c 4000 /dev/urandom > "$out/in/bad_noise.wav"
: > "$out/in/bad_empty.wav"
head -c 200 "$out/in/line1.wav" > "$out/in/bad_cut.wav"
# A list file: relative paths are the list's folder's.
(cd "$out" && ls in | sort | sed 's|^|in/|' > list.txt && echo "# a comment" >> list.txt && echo >> list.txt)

"$vox" lipsync --batch "$out/list.txt" -o "$out/cues" > "$out/batch.log" 2>&1
rc=$?
cat "$out/batch.log"
[ $rc -eq 1 ] || fail "exit $rc with 3 damaged inputs (expected 1)"
[ "$(ls "$out/cues" | wc -l)" -eq 8 ] || fail "$(ls "$out/cues" | wc -l) outputs, expected 8"
for b in bad_noise bad_empty bad_cut; do
  grep -q "^voxface: error: .*$b.wav: " "$out/batch.log" || fail "no error line for $b.wav"
  [ ! -e "$out/cues/$b.tsv" ] || fail "$b.tsv written"
done
grep -q "lipsync: 8 of 11 inputs written to $out/cues, 3 failed" "$out/batch.log" || fail "no summary"
ls "$out/cues" | grep -q tmp && fail "a temporary left behind"
# The same cues as one input at a time.
"$vox" -q lipsync "$out/in/line3.wav" -o "$out/line3.tsv" || fail "single lipsync"
cmp "$out/line3.tsv" "$out/cues/line3.tsv" || fail "the batch's cues differ from a single run's"

# --resume: existing outputs untouched, a missing one made again.
touch -d "2001-01-01" "$out/cues/line1.tsv"
rm "$out/cues/line2.tsv"
"$vox" lipsync --batch "$out/in" -o "$out/cues" --resume > "$out/resume.log" 2>&1
[ $? -eq 1 ] || fail "--resume with the damaged files still there should exit 1"
[ -e "$out/cues/line2.tsv" ] || fail "--resume did not make the missing output"
[ "$(stat -c %Y "$out/cues/line1.tsv")" = "$(date -d 2001-01-01 +%s)" ] || fail "--resume rewrote an output"
grep -q "1 of 11 inputs written to $out/cues (7 done before: --resume), 3 failed" "$out/resume.log" ||
  { cat "$out/resume.log"; fail "no --resume summary"; }

# animate --batch: one motion file per input in the format asked.
rm "$out/in/bad_"*.wav
"$vox" -q animate --batch "$out/in" -o "$out/motion" --format controls.csv --jobs 3 || fail "animate --batch"
[ "$(ls "$out/motion" | wc -l)" -eq 8 ] || fail "animate --batch wrote $(ls "$out/motion" | wc -l) files"
"$vox" -q animate "$out/in/line5.wav" -o "$out/line5.controls.csv" || fail "single animate"
cmp "$out/line5.controls.csv" "$out/motion/line5.controls.csv" || fail "animate --batch differs from a single run"

# Not under ASan (Open MPI's allocations at exit read as leaks): there the threads alone.
if [ "$with_mpi" = 1 ] && command -v mpirun >/dev/null && [ -z "${ASAN_OPTIONS:-}" ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,tcp OMPI_MCA_btl_tcp_if_include=lo OMPI_MCA_oob_tcp_if_include=lo
  mpirun --oversubscribe -np 2 "$vox" lipsync --batch "$out/in" -o "$out/ranks" > "$out/ranks.log" 2>&1 ||
    { cat "$out/ranks.log"; fail "lipsync --batch on 2 ranks"; }
  grep -q "lipsync: 8 inputs on 2 ranks" "$out/ranks.log" || fail "no ranks line"
  for f in "$out"/ranks/*.tsv; do cmp "$f" "$out/cues/$(basename "$f")" || fail "2 ranks wrote another $(basename "$f")"; done
  [ "$(ls "$out/ranks" | wc -l)" -eq 8 ] || fail "2 ranks wrote $(ls "$out/ranks" | wc -l) files"
  # A command that does not share its work is refused on several ranks, not run twice.
  mpirun --oversubscribe -np 2 "$vox" animate "$out/in/line1.wav" -o "$out/twice.json" > "$out/twice.log" 2>&1 &&
    fail "animate without --batch ran on 2 ranks"
  grep -q "usage error: 2 ranks: only .train. and .animate|lipsync --batch. share their work" "$out/twice.log" ||
    { cat "$out/twice.log"; fail "no message for a command that does not share its work"; }
  [ ! -e "$out/twice.json" ] || fail "animate on 2 ranks wrote its output"
fi

# Usage mistakes: exit 2, one line.
"$vox" lipsync "$out/in/line1.wav" --batch "$out/in" -o "$out/x" 2> "$out/u1.log"; [ $? -eq 2 ] || fail "input and --batch"
"$vox" animate "$out/in/line1.wav" -o "$out/x.json" --resume 2> "$out/u2.log"; [ $? -eq 2 ] || fail "--resume alone"
"$vox" animate --batch "$out/in" -o "$out/x" --format nope 2> "$out/u3.log"; [ $? -eq 2 ] || fail "--format nope"
"$vox" lipsync --batch "$out/missing.txt" -o "$out/x" 2> "$out/u4.log"; [ $? -eq 1 ] || fail "a missing list"
grep -q "missing.txt: cannot open the list" "$out/u4.log" || { cat "$out/u4.log"; fail "no message for a missing list"; }
cat "$out"/u*.log
echo "batch: 8 written, 3 reported, --resume, animate, ranks and usage checked"
