# beadpack — the two commands a newcomer needs:  make demo   and   make test
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build demo test asan ci clean bench fuzz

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

# The ASan + UBSan build (build-asan, RelWithDebInfo) and its tests: by default the unit tests
# and the bad-input corpus (what CI runs, docs/exit-codes.md "Sanitizers"); ASAN_LABELS= runs all.
# Any sanitizer report fails the test (UBSan does not recover; LeakSanitizer is on); leaks inside
# Debian's libhdf5 and OSMesa alone are suppressed (tests/lsan.supp, each with its reason).
ASAN_LABELS ?= unit|badinput
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions=$(abspath tests/lsan.supp):print_suppressions=0
asan: deps
	@cmake --preset asan >/dev/null && cmake --build build-asan -j $(JOBS)
	@cd build-asan && $(SANITIZER_ENV) ctest --output-on-failure -j $(JOBS) --timeout 900 $(if $(ASAN_LABELS),-L '$(ASAN_LABELS)')

# What CI runs (.ci/run): the release tests, the sanitizer pass, a short fuzzing smoke pass.
ci: test
	@$(MAKE) --no-print-directory asan
	@$(MAKE) --no-print-directory fuzz FUZZ_SECONDS=8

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
