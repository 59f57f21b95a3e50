# The two quick-start commands: `make demo` and `make test`.
# Each sets up (installs missing Debian packages), builds and runs.

JOBS ?= 2
BUILD ?= build/release
SANITIZE_BUILD ?= build/sanitize
CMAKE_FLAGS ?=

.PHONY: demo test sanitize bench build setup format clean references

# The main job: the paper's three experiments at the quick scale (replaces out/paper-quick).
demo: build
	rm -rf out/paper-quick
	$(BUILD)/apps/trajbench reproduce --quick --figures -o out/paper-quick

test: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure

# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: setup
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRAJBENCH_SANITIZE=ON \
	  -DTRAJBENCH_BUILD_BENCHMARKS=OFF -DTRAJBENCH_TEST_INSTALL=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SANITIZE_BUILD) -j $(JOBS) --output-on-failure

# Recomputes the committed reference optima (issue #10) at the tasks' default options; commit
# the JSON files it writes (the tasks' best_known_value comes from them).
references: build
	$(BUILD)/apps/trajbench reference delta2d --time-limit 120 -o problems/references/delta2d.json
	$(BUILD)/apps/trajbench reference maze2d --time-limit 120 -o problems/references/maze2d.json
	cmake --build $(BUILD) -j $(JOBS)

bench: build
	$(BUILD)/bench/trajbench_bench

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

setup:
	bash scripts/setup.sh

format:
	find core problems reference algorithms harness results apps tests bench \
	  -name '*.h' -o -name '*.cc' | xargs clang-format -i

clean:
	rm -rf build
