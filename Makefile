# beadpack — the two commands a newcomer needs:  make demo   and   make test
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build demo test asan clean bench fuzz

all: build

deps:
	@bash tools/install-deps

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@$(BUILD)/bin/beadpack demo

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

asan: deps
	@cmake --preset asan >/dev/null && cmake --build build-asan -j $(JOBS) && cd build-asan && ctest --output-on-failure -j $(JOBS)

bench: deps
	@cmake --preset bench >/dev/null && cmake --build build-bench -j $(JOBS)

# libFuzzer targets (tests/fuzz/README.md) in build-fuzz with clang, ASan and UBSan; each
# runs FUZZ_SECONDS from the bad-input fixtures and tests/fuzz/corpus (ctest -L fuzz).
FUZZ_SECONDS ?= 60
# The fixtures come from the normal build's beadpack (built first), so build-fuzz compiles only
# the fuzz targets and the libraries they read with.
fuzz: build
	@bash tools/install-deps --fuzz
	@cmake --build $(BUILD) -j $(JOBS) --target badinput_fixtures
	@CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBEADPACK_FUZZ=ON \
	  -DBEADPACK_GUI=OFF -DBEADPACK_FUZZ_SMOKE_SECONDS=$(FUZZ_SECONDS) \
	  -DBEADPACK_FUZZ_BEADPACK=$(abspath $(BUILD))/bin/beadpack \
	  -DBEADPACK_FUZZ_ENGINE=$(abspath $(BUILD))/engine/libbeadpack_engine.a \
	  -DBEADPACK_FUZZ_FIXTURE_HELPER=$(abspath $(BUILD))/tests/badinput_fixtures >/dev/null
	@cmake --build build-fuzz -j $(JOBS) --target fuzz_all
	@cd build-fuzz && ctest --output-on-failure -L fuzz --timeout $$(( $(FUZZ_SECONDS) * 3 + 300 ))

clean:
	rm -rf $(BUILD) build-asan build-debug build-bench build-fuzz
