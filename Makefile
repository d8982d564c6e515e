# helixscan — the commands a newcomer runs. Every target installs what is missing first.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
WERROR := $(if $(HELIX_WERROR),-DHELIX_WERROR=$(HELIX_WERROR),)
RELEASE := build/release
ASAN := build/asan
FUZZ_SECONDS ?= 5
BIN := $(RELEASE)/src/cli/helixscan

.PHONY: deps build asan-build test test-release test-asan fuzz demo bench bench-peers clean

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset release $(WERROR) >/dev/null
	@cmake --build --preset release -j $(JOBS)

test: test-release test-asan fuzz
	@echo "make test: all suites passed"

test-release: build
	@ctest --preset release -j $(JOBS)

# The whole suite again under AddressSanitizer + UBSan, built with clang; the same build holds
# each reader's libFuzzer target (one clang build for both keeps CI short).
asan-build: deps
	@cmake --preset asan $(WERROR) >/dev/null
	@cmake --build --preset asan -j $(JOBS)

test-asan: asan-build
	@ctest --preset asan -j $(JOBS)

# Each reader's fuzzer for a few seconds (FUZZ_SECONDS) from its seed corpus.
fuzz: asan-build
	@scripts/run-fuzzers.sh $(ASAN) $(FUZZ_SECONDS)

demo: build
	@scripts/demo.sh $(BIN)

bench: build
	@scripts/run-benchmarks.sh $(RELEASE)

# The peer benchmarks (issue 4): PCL's OrganizedFastMesh against our triangulation on the same
# 1 M-cell grid, one core, medians of 5 repetitions.
bench-peers: deps
	@scripts/install-peers.sh
	@cmake --preset release $(WERROR) -DHELIX_BENCH_PEERS=ON >/dev/null
	@cmake --build --preset release -j $(JOBS) --target bench_triangulate_pcl
	@$(RELEASE)/bench/bench_triangulate_pcl --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

clean:
	rm -rf build out
