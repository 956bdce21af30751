#!/bin/sh
# run.sh VOXFACE SHARED PYTHONPATH OUT: the Blender add-on's test (addon_test.py) in a background
# Blender with factory settings and its own user-scripts folder under OUT (the add-on is installed
# there from a zip of blender/voxface_blender/), against the CLI's own files for the shared speech
# file: the ARKit CSV and Rhubarb's TSV. Exits 77 (CTest's skip) without Blender or ../shared.
set -eu
[ $# -eq 4 ] || { echo "usage: run.sh VOXFACE SHARED PYTHONPATH OUT" >&2; exit 2; }
cli=$1 shared=$2 pythonpath=$3 out=$4
here=$(cd "$(dirname "$0")" && pwd)
if ! command -v blender >/dev/null 2>&1; then
  echo "SKIP: blender is not installed (scripts/install-deps installs the Debian package)"
  exit 77
fi
speech=$shared/data/speech/jfk.flac
[ -f "$speech" ] || { echo "SKIP: $speech not found (../shared is absent)"; exit 77; }
rm -rf "$out" && mkdir -p "$out/scripts"
"$cli" -q animate "$speech" -o "$out/speech.controls.csv" -o "$out/speech.tsv"
BLENDER_USER_SCRIPTS=$out/scripts PYTHONPATH=$pythonpath VOXFACE_CLI=$cli \
  exec blender -b --factory-startup --python-use-system-env --python-exit-code 1 \
  --python "$here/addon_test.py" -- "$here/../../blender/voxface_blender" "$speech" "$out"
