# swarmforage — two commands set everything up on a fresh Debian machine:
#   make demo   install what is missing, build, run the default configuration
#   make test   install, build, run every test
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_TSAN ?= build-tsan
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=

.PHONY: all deps configure build test test-unit test-asan test-tsan demo bench bench-fidelity format format-check clean

all: build

deps:
	@scripts/deps.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS)

configure: deps $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test-unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Sanitizer builds of the unit tests (ASan+UBSan; TSan for the threaded runner).
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSF_SANITIZE=ON -DSF_BUILD_BENCH=OFF
	cmake --build $(BUILD_ASAN) -j $(JOBS) --target sf_tests swarmforage
	cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -L unit

test-tsan: deps
	cmake -S . -B $(BUILD_TSAN) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSF_TSAN=ON -DSF_BUILD_BENCH=OFF
	cmake --build $(BUILD_TSAN) -j $(JOBS) --target sf_tests swarmforage
	cd $(BUILD_TSAN) && TSAN_OPTIONS=halt_on_error=1 ctest --output-on-failure -j $(JOBS) -L threads

test: test-unit

demo: build
	scripts/demo.sh

bench: build
	$(BUILD)/sf_bench

bench-fidelity: build
	$(BUILD)/swarmforage bench-fidelity --reference ../shared/data/argos-cpfa-random48-14x14.csv

format:
	git ls-files '*.cpp' '*.h' | xargs clang-format -i

format-check:
	git ls-files '*.cpp' '*.h' | xargs clang-format --dry-run --Werror

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_TSAN)
