# swarmforage — two commands set everything up on a fresh Debian machine:
#   make demo   install what swarmforage needs, build it alone, run the demo (scripts/demo.sh)
#   make test   install the development packages too, build everything, run every test
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_TSAN ?= build-tsan
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 60
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=

PREFIX     ?= /usr/local

.PHONY: all deps deps-runtime configure build test test-unit test-asan test-tsan fuzz demo paper \
        install deb bench bench-fidelity format format-check clean

all: build

# Development packages (tests, sanitizers, fuzzing, MPI, browser, benchmarks) on top of the
# runtime ones; `make demo` installs the runtime ones alone.
deps:
	@SF_DEPS_LOG=$(BUILD)/deps.log scripts/deps.sh dev

deps-runtime:
	@SF_DEPS_LOG=$(BUILD)/deps.log scripts/deps.sh runtime

# Every time: a build directory that `make demo` configured without tests gets them, and the
# MPI runner is required (SF_MPI=AUTO, the CMake default, leaves it out when Open MPI is absent).
configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DSF_BUILD_TESTS=ON \
	  -DSF_BUILD_BENCH=ON -DSF_MPI=ON $(CMAKE_ARGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test-unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Sanitizer builds (docs/robustness.md). Any report fails the target: ASan/UBSan/TSan halt
# with a non-zero status, and the CLI tests reject any sanitizer text on stderr.
# -O1 -g1: half the compile time of -O2 -g (gtest-heavy files under ASan), line numbers kept.
# No -DNDEBUG: assert() invariant checks run under the sanitizers (CMakeLists.txt also adds
# -UNDEBUG to SF_SANITIZE / SF_TSAN builds, whatever the build type).
SAN_CMAKE = -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
            -DSF_BUILD_BENCH=OFF $(CMAKE_ARGS)
ASAN_ENV  = ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:detect_stack_use_after_return=1 \
            LSAN_OPTIONS=suppressions=$(CURDIR)/scripts/lsan.supp:print_suppressions=0 \
            UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
TSAN_ENV  = TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1

# ASan+UBSan: every unit test, the bad-input corpus and the crash-safety test.
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) $(SAN_CMAKE) -DSF_SANITIZE=ON
	cmake --build $(BUILD_ASAN) -j $(JOBS) --target sf_tests swarmforage
	cd $(BUILD_ASAN) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS) -L 'unit|robustness'

# TSan: the threaded tests (label threads, their own small binary) and a threaded sweep and
# bench-fidelity through the command line.
test-tsan: deps
	cmake -S . -B $(BUILD_TSAN) $(SAN_CMAKE) -DSF_TSAN=ON
	cmake --build $(BUILD_TSAN) -j $(JOBS) --target sf_threads_tests swarmforage
	cd $(BUILD_TSAN) && $(TSAN_ENV) ctest --output-on-failure -j $(JOBS) -L threads
	@dir=$$(mktemp -d) && trap 'rm -rf "$$dir"' EXIT && \
	  $(TSAN_ENV) $(BUILD_TSAN)/swarmforage sweep tests/bad_inputs/sweep/good.toml \
	    --db "$$dir/tsan.sqlite" --jobs 2 --replicates 6 --quiet && \
	  printf '1, 3000.0\n2, 3500.0\n3, 4100.0\n' > "$$dir/reference.csv" && \
	  $(TSAN_ENV) $(BUILD_TSAN)/swarmforage bench-fidelity --reference "$$dir/reference.csv" \
	    --runs 4 --jobs 2 > /dev/null && \
	  echo "tsan: threaded sweep and bench-fidelity clean"

# libFuzzer targets (clang): FUZZ_SECONDS per target (default 60); a long run:
# make fuzz FUZZ_SECONDS=3600.
fuzz: deps
	scripts/fuzz.sh -b $(BUILD_FUZZ) -t $(FUZZ_SECONDS)

test: test-unit test-asan test-tsan

demo:
	@BUILD=$(BUILD) JOBS=$(JOBS) scripts/demo.sh demo

# The paper's three experiments at 50 replicates and one report with its claims checked
# (paper-out/; docs/report.md).
paper:
	@BUILD=$(BUILD) JOBS=$(JOBS) scripts/demo.sh paper

# The binary, the report's Python package, experiment files, man pages and bash completion
# under PREFIX (cmake/install.cmake), and the Python module when built (docs/python.md); `make deb` packs the same into build/swarmforage_*.deb.
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

deb: build
	cd $(BUILD) && cpack -G DEB

bench: build
	$(BUILD)/sf_bench

bench-fidelity: build
	$(BUILD)/swarmforage bench-fidelity

format:
	git ls-files '*.cpp' '*.h' | xargs clang-format -i

format-check:
	git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_TSAN) $(BUILD_FUZZ)
