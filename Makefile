# Entry points. `make demo` and `make test` do all set-up on a fresh Debian machine.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure build test demo bench clean default-model

all: build

deps:
	./scripts/install-deps

configure: deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

demo: build
	mkdir -p out
	$(BUILD)/bin/voxface demo figure8 --out out/figure8
	@echo "demo: wrote out/figure8/report.json and out/figure8/figure8.png"

bench: build
	@for b in $(BUILD)/bin/bench_*; do echo "== $$b"; $$b; done

# models/default.vxf: every clip of the shared GRID s1 subset, default options, seed 1
# (docs/train-eval.md). Deterministic: the same clips and seed give the same model.
SHARED ?= ../shared
default-model: build
	@test -d $(SHARED)/data/grid-s1/video || { echo "default-model: $(SHARED)/data/grid-s1/video not found (set SHARED=...)"; exit 1; }
	mkdir -p models
	$(BUILD)/bin/voxface train $(sort $(wildcard $(SHARED)/data/grid-s1/video/*.mpg)) --seed 1 -o models/default.vxf
	@ls -l models/default.vxf

clean:
	rm -rf $(BUILD)
