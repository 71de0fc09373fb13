# The README's commands. Each target does its own set-up: install what is missing, configure, build.
BUILD ?= build
RELEASE ?= build-release
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test bench course variants tune-baseline demo format clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo

$(RELEASE)/build.ninja: | deps
	cmake -S . -B $(RELEASE) -G Ninja -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: deps $(RELEASE)/build.ninja
	cmake --build $(RELEASE) -j $(JOBS) --target benchmarks
	@for b in $(RELEASE)/bench/*_bench; do \
	  echo "== $$b"; $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true || exit 1; \
	done

# The benchmark course (docs/course.md): every scenario of scenarios/course for both controllers.
course: build
	$(BUILD)/apps/terrapod/terrapod bench scenarios/course --jobs $(JOBS) --out out/course

# Variants of the scenarios that carry their tests' criteria, judged by them (docs/scenarios.md).
variants: deps $(RELEASE)/build.ninja
	cmake --build $(RELEASE) -j $(JOBS) --target terrapod
	scripts/variants $(RELEASE)/apps/terrapod/terrapod out

# The baseline's tuning sweep on flat ground (docs/baseline.md).
tune-baseline: configure
	cmake --build $(BUILD) -j $(JOBS) --target tune_fixed_tripod
	$(BUILD)/bench/tune_fixed_tripod $(JOBS)

# only the command, not the tests, and in the Release build of `make bench` (no debug info):
# a fresh machine gets to the demo sooner
demo: deps $(RELEASE)/build.ninja
	cmake --build $(RELEASE) -j $(JOBS) --target terrapod
	@scripts/demo $(RELEASE)/apps/terrapod/terrapod out/demo

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

clean:
	rm -rf $(BUILD) $(RELEASE)
