#!/bin/sh
# export_head.sh VOXFACE OUT.glb|OUT.gltf...: the glTF checks' fixture. Speaks a 2.8 s sentence
# with espeak-ng (WAV beside the first output) and animates it into each OUT with the default
# model. Old outputs go first, so a failed export cannot leave a stale file for the checks.
set -eu
[ $# -ge 2 ] || { echo "usage: export_head.sh VOXFACE OUT.glb|OUT.gltf..." >&2; exit 2; }
voxface=$1
shift
for out in "$@"; do rm -f "$out"; done
dir=$(dirname "$1")
mkdir -p "$dir"
command -v espeak-ng >/dev/null 2>&1 || { echo "FAIL: espeak-ng is not installed (scripts/install-deps installs it)"; exit 1; }
espeak-ng -v en -s 150 -w "$dir/speech.wav" "Place blue at F two now, please."
for out in "$@"; do
  "$voxface" animate "$dir/speech.wav" -o "$out" || { echo "FAIL: $out: voxface animate exited $?"; exit 1; }
  [ -s "$out" ] || { echo "FAIL: $out: voxface animate wrote nothing"; exit 1; }
  echo "wrote $out ($(wc -c < "$out") bytes)"
done
