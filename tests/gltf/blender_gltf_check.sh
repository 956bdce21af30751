#!/bin/sh
# blender_gltf_check.sh FILE: blender_gltf_check.py in a background Blender with factory settings
# (no user add-ons or preferences). Exits 77 (CTest's skip) when Blender is not installed.
here=$(dirname "$0")
[ $# -eq 1 ] || { echo "usage: blender_gltf_check.sh FILE.glb|FILE.gltf" >&2; exit 2; }
if ! command -v blender >/dev/null 2>&1; then
  echo "SKIP: blender is not installed (scripts/install-deps installs the Debian package)"
  exit 77
fi
exec blender -b --factory-startup --python-exit-code 1 --python "$here/blender_gltf_check.py" -- "$1"
