#!/usr/bin/env bash
# Regenerates the seed corpora in fuzz/corpus/ (committed; run this only to refresh them): the
# models, tracks, JSON, WAV/AIFF/FLAC/AU and raw PCM seeds come from the project's own code
# (fuzz_make_seeds, built here in the `make fuzz` folder), the container and codec seeds from the
# ffmpeg CLI, as the decode and video tests make theirs. Every seed is tiny (0.1 s of audio, two 32x24 frames):
# a small input runs thousands of times a second and its mutations reach the same code.
#
# Usage: fuzz/make-seeds.sh [BUILD]   (default build-asan, where `make fuzz` builds)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-asan}
corpus="$root/fuzz/corpus"
cmake --build "$build" --target fuzz_make_seeds -j "$(nproc)" >/dev/null
"$build/fuzz/fuzz_make_seeds" "$corpus" "$root/models/default.vxf"

ff() { ffmpeg -hide_banner -nostdin -loglevel error -y "$@"; }
# Bit-exact output: no encoder version strings or dates, so a refresh changes only what changed.
exact=(-map_metadata -1 -fflags +bitexact -flags:v +bitexact -flags:a +bitexact)
tone=(-f lavfi -i "sine=frequency=440:sample_rate=8000:duration=0.1")
pattern=(-f lavfi -i "testsrc=size=32x24:rate=25" -frames:v 2)

a="$corpus/fuzz_audio_ffmpeg"
mkdir -p "$a"
ff "${tone[@]}" "${exact[@]}" -c:a mp2 -b:a 32k -f mpeg "$a/mp2.mpg"     # GRID's audio codec
ff "${tone[@]}" "${exact[@]}" -c:a aac -b:a 16k "$a/aac.m4a"
ff "${tone[@]}" "${exact[@]}" -c:a libvorbis -ar 8000 "$a/vorbis.mka"
ff "${tone[@]}" "${exact[@]}" -c:a ac3 -b:a 32k "$a/ac3.ac3"
ff "${tone[@]}" "${exact[@]}" -c:a pcm_s16le -ac 2 "$a/stereo.wav"
ff "${tone[@]}" "${exact[@]}" -c:a adpcm_ima_wav "$a/adpcm.wav"

v="$corpus/fuzz_video"
mkdir -p "$v"
ff "${pattern[@]}" "${exact[@]}" -c:v mpeg1video -q:v 31 -f mpeg "$v/mpeg1.mpg"   # GRID's video codec
ff "${pattern[@]}" "${exact[@]}" -c:v libx264 -preset ultrafast -crf 51 -pix_fmt yuv420p "$v/h264.mp4"
ff "${pattern[@]}" "${exact[@]}" -c:v mjpeg -q:v 31 "$v/mjpeg.avi"
ff "${pattern[@]}" "${exact[@]}" -c:v libvpx -b:v 10k "$v/vp8.webm"
ff "${pattern[@]}" "${exact[@]}" -c:v rawvideo -pix_fmt gray -s 8x6 "$v/gray.nut"

du -sh "$corpus"
