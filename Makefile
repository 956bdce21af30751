# Entry points. `make demo` and `make test` do all set-up on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test test-sanitize test-tsan demo bench clean default-model docs-options fuzz fuzz-run

all: build

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

# The suite under sanitizers, each in its own build folder (tests/sanitizers/run.sh; docs/DEVELOPING.md
# "Sanitizers"): ASan + UBSan (clang, the build the fuzz targets come from too) over the whole
# suite less the tests listed with their reasons in tests/sanitizers/asan_trimmed.txt; TSan (GCC)
# over the tests that run threads (tsan_tests.txt). Any sanitizer report fails the run, also one
# from a child process whose failure a test expects.
ASAN_BUILD ?= build-asan
TSAN_BUILD ?= build-tsan
test-sanitize: deps
	tests/sanitizers/run.sh asan $(ASAN_BUILD) $(JOBS)

test-tsan: deps
	tests/sanitizers/run.sh tsan $(TSAN_BUILD) $(JOBS)

# The main job: a sentence spoken by espeak-ng, animated once with the embedded default model
# (models/default.vxf, trained on GRID s1 with the dlib landmark tracker) and written as motion
# data, a preview video with sound (the motion as learnt, --gain 1), the textured 3D head turning
# slowly (video and glTF) and Rhubarb's mouth cues; then the TR-98-20 Figure 4 experiment.
DEMO_TEXT ?= Place blue at F two now. Set the green lamp by seven, please.
demo: build
	mkdir -p out
	espeak-ng -v en -s 150 -w out/demo.wav "$(DEMO_TEXT)"
	$(BUILD)/bin/voxface animate out/demo.wav -o out/demo.json -o out/demo.mp4 -o out/demo.3d.mp4 --yaw 15 \
	  -o out/demo.glb -o out/demo.tsv
	$(BUILD)/bin/voxface demo figure8 --out out/figure8
	@echo "demo: wrote out/demo.json, out/demo.mp4, out/demo.3d.mp4 (the 3D head), out/demo.glb (glTF with morph targets), out/demo.tsv (Rhubarb's mouth cues), out/figure8/report.json and out/figure8/figure8.png"

bench: build
	@for b in $(BUILD)/bin/bench_*; do echo "== $$b"; $$b; done

# models/default.vxf: every clip of the shared GRID s1 subset, default options, seed 1
# (docs/train-eval.md). Deterministic: the same clips and seed give the same model.
SHARED ?= ../shared
default-model: build
	@test -d $(SHARED)/data/grid-s1/video || { echo "default-model: $(SHARED)/data/grid-s1/video not found (set SHARED=...)"; exit 1; }
	mkdir -p models
	$(BUILD)/bin/voxface train $(sort $(wildcard $(SHARED)/data/grid-s1/video/*.mpg)) --seed 1 --phonetic -o models/default.vxf
	@ls -l models/default.vxf

# docs/options.md from the option tables (a test checks the committed page equals this).
docs-options: build
	$(BUILD)/bin/voxface options --markdown > docs/options.md.tmp && mv docs/options.md.tmp docs/options.md

# libFuzzer targets for every parser (fuzz/README.md), with ASan + UBSan, built with clang in the
# same folder and with the same flags as `make test-sanitize` (after it, nothing is compiled
# again): the normal build is untouched. `make fuzz-run SECONDS=N` runs each target for N seconds
# on a scratch copy of its seed corpus and fails on any crash, leak or timeout.
FUZZ_BUILD ?= $(ASAN_BUILD)
SECONDS ?= 60
fuzz: deps
	tests/sanitizers/run.sh asan $(FUZZ_BUILD) $(JOBS) --build fuzz_all

fuzz-run: fuzz
	fuzz/run.sh $(FUZZ_BUILD) $(SECONDS)

clean:
	rm -rf $(BUILD)
