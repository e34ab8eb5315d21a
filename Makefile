# beadpack — the two commands a newcomer needs:  make demo   and   make test
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build demo test asan clean bench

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

clean:
	rm -rf $(BUILD) build-asan build-debug build-bench
