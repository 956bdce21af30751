# Sourced by the hour benchmarks (export_hour.sh, live_speed.sh): an hour of speech, the shared
# GRID s1 audio (297.8 s) twelve times over, 16 kHz mono WAV, made in a temporary folder that is
# removed on exit. Sets $work and $shared; fails with a message when ../shared is not there.
shared=${SHARED:-../shared}
[ -d "$shared/data/grid-s1/video" ] || { echo "$(basename "$0"): $shared/data/grid-s1/video not found (set SHARED=...)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for f in "$shared"/data/grid-s1/video/*.mpg; do
  ffmpeg -v error -y -i "$f" -ac 1 -ar 16000 "$work/$(basename "$f" .mpg).wav"
done
sox $(ls "$work"/*.wav | sort) "$work/all.wav"
sox $(for _ in $(seq 12); do echo "$work/all.wav"; done) "$work/hour.wav"
