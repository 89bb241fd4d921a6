# Crossroads: the user's front door. `make demo` and `make test` do everything on a fresh
# Debian 12 machine (as root): missing packages are installed by scripts/install-deps.sh.
BUILD     ?= build
JOBS      ?= $(shell nproc)
CTEST_JOBS ?= $(JOBS)
BIN       := $(BUILD)/bin
SHARED    ?= ../shared
export SUMO_HOME ?= /usr/share/sumo

.PHONY: all deps build test test-unit asan fuzz demo packs bench eval-demo clean help dev header-check function-length format-check tidy golden train paper

all: build

help:
	@echo "make demo      install what is missing, build, reconstruct the demo corridor, write its pack and GEH report"
	@echo "make test      install, build and run the whole test suite (CTest)"
	@echo "make build     build everything into $(BUILD)/ (commands in $(BIN)/)"
	@echo "make packs     every scenario pack into networks/ with its GEH report in reports/"
	@echo "make bench     benchmarks (speed ratios measured side by side)"
	@echo "make eval-demo policy runner experiments on the demo pack"
	@echo "make train     learn the RV policy (train) and ship it with its record in data/policies/"
	@echo "make paper     the paper's experiments (Table 3, congestion map, blackout, drop, V2V) into reports/paper"
	@echo "make asan      build the unit tests with AddressSanitizer+UBSan in build-asan/ and run them (not the real-data ones)"
	@echo "make dev       a -Werror Debug build in build-dev/ with every lib/ header compiled on its own (header-check)"
	@echo "make function-length / format-check / tidy   functions over 80 lines, clang-format and clang-tidy reports"
	@echo "make golden GOLDEN_REF=REV   outputs of the demo and Chattanooga packs byte-compared with those of REV"
	@echo "make fuzz      build the libFuzzer targets (clang) in build-fuzz/ and run each for FUZZ_SECONDS (default 120)"

# The install script is quick when nothing is missing.
deps:
	@bash scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(CTEST_JOBS)

test-unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(CTEST_JOBS) -L unit

# The unit tests only, without the `real` label (whole Chattanooga reconstructions, minutes each
# even without ASan): .ci/run runs this after `make test`, inside CI's time budget.
ASAN_TESTS ?= -L unit -LE real
asan: deps
	cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCROSSROADS_SANITIZE=ON
	cmake --build build-asan -j $(JOBS) --target unit_tests
	cd build-asan && ASAN_OPTIONS=detect_leaks=0 ctest --output-on-failure -j $(CTEST_JOBS) $(ASAN_TESTS)

# libFuzzer targets for every reader of user files (fuzz/, scripts/fuzz.sh); needs clang, which
# only this target installs. FUZZ_TARGETS picks some (counts sites net utdf mlp).
FUZZ_SECONDS ?= 120
FUZZ_TARGETS ?=
fuzz:
	@bash scripts/install-deps.sh fuzz
	cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DCROSSROADS_FUZZ=ON -DCROSSROADS_TESTS=OFF
	cmake --build build-fuzz -j $(JOBS) --target fuzzers
	FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/fuzz.sh $(FUZZ_TARGETS)

# Developer checks (issue 14): a -Werror build with every header compiled on its own in
# build-dev/, the function-length limit, clang-format and clang-tidy (.clang-format, .clang-tidy).
dev: deps
	cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Debug -DCROSSROADS_WERROR=ON -DCROSSROADS_HEADER_CHECK=ON
	cmake --build build-dev -j $(JOBS)

header-check: deps
	cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Debug -DCROSSROADS_WERROR=ON -DCROSSROADS_HEADER_CHECK=ON
	cmake --build build-dev -j $(JOBS) --target header_check

function-length:
	@bash scripts/function-length.sh lib

FORMAT_FILES ?= $(shell git ls-files 'lib/*.cpp' 'lib/*.hpp' 'tools/*.cpp' 'tests/*.cpp' 'tests/*.hpp' 'fuzz/*.cpp')
format-check:
	clang-format --dry-run -Werror $(FORMAT_FILES)

TIDY_FILES ?= $(shell git ls-files 'lib/*.cpp' 'tools/*.cpp')
tidy: $(BUILD)/CMakeCache.txt
	clang-tidy -p $(BUILD) --quiet $(TIDY_FILES)

# Behaviour unchanged by a refactoring (scripts/golden.sh): the packs' outputs of GOLDEN_REF's
# binaries against the working tree's build.
GOLDEN_REF ?= main
golden: build
	bash scripts/golden.sh $(GOLDEN_REF)

clean:
	rm -rf $(BUILD) build-asan build-fuzz build-dev

include mk/packs.mk
include mk/bench.mk
include mk/eval.mk
include mk/train.mk
include mk/paper.mk
