#!/usr/bin/env bash
# The Python bindings' overhead on what a user runs (issue 11: within 10 % of the CLI's CPU):
# one hour of speech (espeak-ng's sentence looped with sox into a 16 kHz mono WAV in /tmp)
# animated by the CLI, `voxface animate X.wav -o /tmp/x.json`, and by a whole Python process,
# `import voxface; Model.load().animate(X.wav)` (interpreter start and import included); and,
# for a like-for-like figure, Python also writing the same JSON. CPU = user + system, from
# /usr/bin/time; each figure is the best of RUNS rounds (the 2-core box has neighbours).
# Usage: bench/python_animate.sh [BUILD_DIR] [RUNS]
set -euo pipefail
build=${1:-build}
runs=${2:-5}
bin="$build/bin/voxface"
py=/usr/bin/python3
[ -x "$bin" ] || { echo "python_animate: $bin not built" >&2; exit 1; }
[ -d "$build/python/voxface" ] || { echo "python_animate: $build/python/voxface not built" >&2; exit 1; }
hour=/tmp/voxface-hour.wav
if [ ! -s "$hour" ]; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  espeak-ng -w "$work/s.wav" "Place blue at F two now. Set the green lamp by seven, please."
  # repeat N plays the sentence N+1 times; trim to exactly 3600 s.
  sox "$work/s.wav" -r 16000 -c 1 -b 16 "$hour" repeat 1000 trim 0 3600
fi
echo "input: $hour, $(soxi -D "$hour") s at $(soxi -r "$hour") Hz"

# CPU seconds (user + system) of one run of a command.
cpu() {
  /usr/bin/time -o /tmp/voxface-time.txt -f %U+%S "$@" > /dev/null 2>&1
  tail -1 /tmp/voxface-time.txt | bc -l
}
min() { echo "$1 $2" | awk '{print ($1 < $2 ? $1 : $2)}'; }
export PYTHONPATH="$build/python"
# The three interleaved in each round, so a neighbour's load falls on all of them alike.
cli=1e9 pya=1e9 pyj=1e9
for _ in $(seq "$runs"); do
  cli=$(min "$(cpu "$bin" -q animate "$hour" -o /tmp/x.json)" "$cli")
  pya=$(min "$(cpu $py -c "import voxface; voxface.Model.load().animate('$hour')")" "$pya")
  pyj=$(min "$(cpu $py -c "import voxface; voxface.Model.load().animate('$hour').save('/tmp/x-py.json')")" "$pyj")
done
cmp -s /tmp/x.json /tmp/x-py.json && same="byte-identical" || same="DIFFERENT"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "CLI animate -o x.json:       ${cli} s CPU"
echo "python animate(path):        ${pya} s CPU  ratio $(echo "$pya / $cli" | bc -l | cut -c1-5)"
echo "python animate + save json:  ${pyj} s CPU  ratio $(echo "$pyj / $cli" | bc -l | cut -c1-5) (JSON $same)"
