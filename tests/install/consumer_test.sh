#!/bin/sh
# Installs a build tree into a scratch prefix and uses it as an outsider would: a CMake project
# with find_package(voxface), a C program with pkg-config, and the installed CLI after the prefix
# is moved (the default model is embedded, the libraries are found through RPATH $ORIGIN).
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$(cd "$1" && pwd)
src=$(cd "$2" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/voxface-install.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "consumer_test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$tmp/p" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "install failed"; }
for f in lib/libvoxface.so lib/libvoxface.so.0 lib/libvoxface.so.0.1.0 lib/libvoxface_train.so.0 \
         lib/libvoxface_live.so.0 bin/voxface \
         include/voxface/voxface.hpp include/voxface/voxface.h include/voxface/export.h \
         include/voxface/features.hpp include/voxface/lipsync.hpp include/voxface/train.hpp include/voxface/live.hpp \
         share/voxface/default.vxf share/voxface/ATTRIBUTION.md lib/cmake/voxface/voxfaceConfig.cmake \
         lib/cmake/voxface/voxfaceConfigVersion.cmake lib/cmake/voxface/voxfaceTargets.cmake lib/pkgconfig/voxface.pc; do
  [ -e "$tmp/p/$f" ] || fail "$f is not installed"
done
# Only the public headers: nothing of src/ leaks into include/.
[ "$(ls "$tmp/p/include/voxface" | wc -l)" -eq 8 ] || fail "include/voxface holds more than the 8 public headers"
# What leaves the libraries (src/api/libvoxface.map): libvoxface's public API under VOXFACE_0 and
# its runtime internals (vox::) only under VOXFACE_PRIVATE, for libvoxface_train; the training
# library exports no vox:: at all, and no vox:: function is defined in both (one copy each).
rt="$tmp/p/lib/libvoxface.so.0.1.0"
tr="$tmp/p/lib/libvoxface_train.so.0.1.0"
nm -D --defined-only --with-symbol-versions "$rt" | c++filt >"$tmp/rt.syms"
leaked=$(grep ' vox::' "$tmp/rt.syms" | grep -v '@@VOXFACE_PRIVATE$' || true)
[ -z "$leaked" ] || fail "libvoxface exports vox:: outside VOXFACE_PRIVATE: $(echo "$leaked" | head -3)"
grep -q ' voxface::Model::Load(.*@@VOXFACE_0$' "$tmp/rt.syms" || fail "libvoxface's public API is not under VOXFACE_0"
grep -q ' vf_model_load@@VOXFACE_0$' "$tmp/rt.syms" || fail "libvoxface's C API is not under VOXFACE_0"
for lib in "$tr" "$tmp/p/lib/libvoxface_cluster.so.0.1.0"; do
  leaked=$(nm -D --defined-only "$lib" | c++filt | grep ' vox::' || true)
  [ -z "$leaked" ] || fail "$(basename "$lib") exports internal symbols: $(echo "$leaked" | head -3)"
done
# Functions of vox:: defined in both libraries, of any kind (T, and the t / W copies C++ makes of
# inline functions and implicit special members wherever they are used): none, one copy each
# (docs/DEVELOPING.md "Symbol visibility": declare special members and define them in a .cpp).
defined() { nm -C --defined-only "$1" | sed -n 's/^[0-9a-f]* [TtWw] \(vox::.*\)$/\1/p' | sort -u; }
both=$(defined "$rt" >"$tmp/rt.t"; defined "$tr" >"$tmp/tr.t"; comm -12 "$tmp/rt.t" "$tmp/tr.t")
[ -z "$both" ] || fail "vox:: functions defined in both libraries: $(echo "$both" | head -3)"
objdump -p "$tmp/p/lib/libvoxface.so.0.1.0" | grep -q 'SONAME *libvoxface.so.0$' || fail "libvoxface's SONAME is not libvoxface.so.0"
# Nothing installed points back at the build tree (the build RPATH is stripped on install).
for f in bin/voxface lib/libvoxface.so.0.1.0 lib/libvoxface_train.so.0.1.0 lib/libvoxface_live.so.0.1.0 \
         lib/libvoxface_cluster.so.0.1.0; do
  if objdump -p "$tmp/p/$f" | grep -E 'R(UN)?PATH' | grep -q "$build"; then fail "$f keeps the build tree in its RPATH"; fi
done
if grep -rq "$build" "$tmp/p/lib/cmake" "$tmp/p/lib/pkgconfig"; then fail "the package files name the build tree"; fi

# The input every consumer animates, and the motion the build tree's own CLI writes for it: what
# the installed libraries must reproduce byte for byte. Speech from espeak-ng (scripts/install-deps);
# without it a tone from the ffmpeg CLI serves as well, the comparison being the point.
if command -v espeak-ng >/dev/null 2>&1; then
  espeak-ng -w "$tmp/speech.wav" "Place blue at F two now."
elif command -v ffmpeg >/dev/null 2>&1; then
  ffmpeg -v error -f lavfi -i sine=frequency=220:duration=1 "$tmp/speech.wav"
else
  fail "neither espeak-ng nor ffmpeg is installed to write a WAV (scripts/install-deps installs both)"
fi
"$build/bin/voxface" -q animate "$tmp/speech.wav" -o "$tmp/expected.json" || fail "the build tree's voxface animate failed"
frames=$(grep -c '^,\?{"frame": ' "$tmp/expected.json")
[ "$frames" -gt 10 ] || fail "the build tree's motion has $frames frames"
same() { cmp -s "$1" "$tmp/expected.json" || fail "$2 wrote another motion than the build tree's CLI ($(wc -c <"$1") bytes, expected $(wc -c <"$tmp/expected.json"))"; }

# CMake: only find_package(voxface) and the prefix.
cmake -S "$src/tests/install/consumer" -B "$tmp/cmake-consumer" -DCMAKE_PREFIX_PATH="$tmp/p" \
  -DCMAKE_BUILD_TYPE=Release >"$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "consumer configure failed"; }
cmake --build "$tmp/cmake-consumer" >>"$tmp/consumer.log" 2>&1 || { cat "$tmp/consumer.log"; fail "consumer build failed"; }
out=$("$tmp/cmake-consumer/consumer" "$tmp/speech.wav" "$tmp/cpp.json") || fail "consumer failed: $out"
echo "$out"
[ "$out" = "voxface 0.1.0: $frames frames of 68 points" ] || fail "consumer printed '$out' ($frames frames expected)"
same "$tmp/cpp.json" "the CMake consumer"
# The training options as the build tree's CLI lists them: the table's size, one line each.
options=$("$build/bin/voxface" options --markdown | grep -c '^| `')
train_options=$("$build/bin/voxface" options --markdown | sed -n '/^## Training/,$p' | grep -c '^| `')
[ "$train_options" -gt 10 ] && [ "$train_options" -lt "$options" ] || fail "voxface options lists $train_options training options of $options"
out=$("$tmp/cmake-consumer/train_consumer") || fail "train consumer failed: $out"
echo "$out"
[ "$(echo "$out" | sed -n 1p)" = "$train_options training options, states 30" ] ||
  fail "train consumer printed '$out' ($train_options options expected)"
case $(echo "$out" | sed -n 2p) in
  "error: option 'states': 'many' is not valid"*) ;;
  *) fail "train consumer printed '$out' (the bad value's error expected)" ;;
esac
deps=$(ldd "$tmp/cmake-consumer/consumer")
echo "$deps" | grep -q "libvoxface.so.0 => $tmp/p/lib/" || fail "consumer does not load the installed libvoxface: $deps"
if echo "$deps" | grep -q libopencv; then fail "the runtime pulls in OpenCV: $deps"; fi
if echo "$deps" | grep -q libvoxface_train; then fail "the runtime pulls in libvoxface_train"; fi

# C with pkg-config.
export PKG_CONFIG_PATH="$tmp/p/lib/pkgconfig"
flags=$(pkg-config --cflags --libs voxface) || fail "pkg-config does not know voxface"
libdir=$(pkg-config --variable=libdir voxface)
# The .pc is relocatable (libdir relative to the .pc's own folder): the prefix's lib once resolved.
[ "$(cd "$libdir" && pwd -P)" = "$(cd "$tmp/p/lib" && pwd -P)" ] || fail "pkg-config's libdir '$libdir' is not the prefix's $tmp/p/lib"
[ "$(pkg-config --modversion voxface)" = 0.1.0 ] || fail "pkg-config gives version '$(pkg-config --modversion voxface)'"
# shellcheck disable=SC2086 # the flags are several words
cc -std=c99 -Wall -Wextra -pedantic -Werror -o "$tmp/c-consumer" "$src/tests/install/consumer/main.c" $flags -lm \
  -Wl,-rpath,"$libdir" || fail "C consumer build failed (flags: $flags)"
out=$("$tmp/c-consumer" "$tmp/speech.wav" "$tmp/c.json") || fail "C consumer failed: $out"
echo "$out"
[ "$out" = "voxface 0.1.0 (C): $frames frames of 68 points" ] || fail "C consumer printed '$out' ($frames frames expected)"
same "$tmp/c.json" "the C consumer"

# The installed CLI, moved: nothing points back at the build tree or the first prefix.
mv "$tmp/p" "$tmp/moved"
ldd "$tmp/moved/bin/voxface" | grep -q "libvoxface.so.0 => $tmp/moved/" || fail "bin/voxface does not find the moved libvoxface"
(cd "$tmp" && env -u LD_LIBRARY_PATH "$tmp/moved/bin/voxface" -q animate speech.wav -o speech.json) || fail "moved bin/voxface animate failed"
same "$tmp/speech.json" "the moved CLI"
echo "consumer_test: installed, consumed by CMake and pkg-config, relocated CLI animated speech.wav"
