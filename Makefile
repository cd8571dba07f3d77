# The two commands of the quick start, and a few for developers.
#   make demo   install what is missing, build, run the main job
#   make test   the same set-up, then every test (ctest)
BUILD ?= build
JOBS ?= $(shell nproc)
SHADELAB = $(BUILD)/src/cli/shadelab
DEMO = $(BUILD)/demo

FUZZ_SECONDS ?= 60

.PHONY: all deps build demo test sanitize-configure sanitize fuzz bench report scenes goldens format format-check clean

all: build

deps:
	@bash .ci/install-deps

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

# The demo builds only what it runs (the shadelab executable, its OpenImageIO module and the
# Mesa harness), so a new machine shows its first image without building every test; `make
# test` still builds everything.
DEMO_TARGETS = shadelab shadelab_oiio shadelab-mesa
demo: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS) --target $(DEMO_TARGETS)
	@bash .ci/demo $(SHADELAB) $(DEMO)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# One clang tree, $(BUILD)-asan, serves `make sanitize` and `make fuzz`: every library and test
# built with AddressSanitizer + UndefinedBehaviorSanitizer and libFuzzer's coverage, and the
# fuzz targets of tests/fuzz linked with libFuzzer. -O1 -g1: line-level stacks, most of -O2's
# speed (as libFuzzer's documentation suggests), a lighter build than RelWithDebInfo's -O2 -g.
SANITIZE_BUILD = $(BUILD)-asan
sanitize-configure: deps
	@CC=clang-14 CXX=clang++-14 cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" -DSHADELAB_FUZZ=ON -DSHADELAB_BUILD_BENCHMARKS=OFF -DSHADELAB_BUILD_ORACLE=OFF >/dev/null

# Every GoogleTest binary but the Mesa oracle's (labels unit and integration; Mesa's own leaks
# would drown ours, so the oracle, label oracle, is not even built) under the sanitizers. The
# render, helper, browser, validator, gl, slurm and corpus tests are not run here.
sanitize: sanitize-configure
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	@cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -L '^(unit|integration)$$'

# The libFuzzer targets of tests/fuzz (README there), each run for FUZZ_SECONDS (.ci/fuzz); only
# the targets and the libraries they link are built (nothing more after `make sanitize`).
fuzz: sanitize-configure
	@cmake --build $(SANITIZE_BUILD) -j $(JOBS) --target $$(sed 's/^/fuzz_/' $(SANITIZE_BUILD)/fuzz_targets.txt)
	@FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_RUNS=$(FUZZ_RUNS) bash .ci/fuzz $(SANITIZE_BUILD)

# Regenerates the published gallery report in reports/ (.ci/gallery-report says what it holds).
report: build
	@bash .ci/gallery-report $(SHADELAB) reports


# Refreshes the golden images of the rasterizer regression suite (tests/regression/goldens).
goldens: build
	@cd $(BUILD) && SHADELAB_UPDATE_GOLDENS=1 ctest -L '^render$$' -j $(JOBS) >/dev/null
	@echo "goldens: refreshed tests/regression/goldens; review 'git status' before committing"

scenes: build
	@bash scenes/generate.sh $(SHADELAB)

bench: build
	@bash .ci/bench $(BUILD)

# The C++ sources in .clang-format's layout: format-check fails on any file clang-format would
# change (CI runs it); format rewrites them.
FORMAT_FILES = $(shell git ls-files '*.cpp' '*.h')
format: deps
	@clang-format-14 -i $(FORMAT_FILES)

format-check: deps
	@clang-format-14 --dry-run --Werror $(FORMAT_FILES) && echo "format-check: $(words $(FORMAT_FILES)) files as .clang-format lays them out"

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-fuzz  # -fuzz: the libFuzzer tree of older checkouts
