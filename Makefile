# The two quick-start commands: `make demo` and `make test`.
# Each sets up (installs missing Debian packages), builds and runs.

JOBS ?= 2
BUILD ?= build/release
SANITIZE_BUILD ?= build/sanitize
FUZZ_BUILD ?= build/fuzz
FUZZ_SECONDS ?= 60
FUZZ_CLOCK ?= wall
FUZZ_TARGETS ?= spec options trial_record result_folder merge shard
TSAN_BUILD ?= build/tsan
CLANG_CXX ?= clang++-14
CMAKE_FLAGS ?=

.PHONY: demo test sanitize sanitize-build fuzz tsan bench reader-scale build setup format clean references \
  docs docs-check reference-docs archive

# The main job: the paper's three experiments at the quick scale (replaces out/paper-quick).
demo: build
	rm -rf out/paper-quick
	$(BUILD)/apps/trajbench reproduce --quick --figures -o out/paper-quick

test: build
	ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure

# The test suite built with AddressSanitizer and UndefinedBehaviorSanitizer (sanitize-build
# builds it only, so that .ci/run can time the build and the tests apart). -O1 (what ASan's
# documentation advises) and -g1 (line tables: reports keep file and line) compile in half the
# CPU time of RelWithDebInfo's -O2 -g (docs/testing-and-fuzzing.md).
SANITIZE_FLAGS ?= -O1 -g1 -DNDEBUG
sanitize-build: setup
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTRAJBENCH_SANITIZE=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_FLAGS)" \
	  -DTRAJBENCH_BUILD_BENCHMARKS=OFF -DTRAJBENCH_TEST_INSTALL=OFF \
	  -DTRAJBENCH_BUILD_PYTHON=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
sanitize: sanitize-build
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir $(SANITIZE_BUILD) -j $(JOBS) --output-on-failure \
	  $(if $(SANITIZE_EXCLUDE),-E '$(SANITIZE_EXCLUDE)')

# Tests to leave out under ASan (a ctest -E regex); none by default.
SANITIZE_EXCLUDE ?=

# The libFuzzer targets of fuzz/ (clang, ASan, UBSan), each run for FUZZ_SECONDS from seeds made
# of the real files; fails on any crash, which it leaves in $(FUZZ_BUILD)/crashes.
# FUZZ_CLOCK=cpu counts FUZZ_SECONDS as CPU time per target (for a loaded machine).
fuzz: setup
	CXX=$(CLANG_CXX) cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DTRAJBENCH_FUZZ=ON -DTRAJBENCH_BUILD_TESTS=OFF -DTRAJBENCH_BUILD_BENCHMARKS=OFF $(CMAKE_FLAGS)
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	FUZZ_CLOCK=$(FUZZ_CLOCK) bash fuzz/run.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The threaded paths (batch evaluation, the runner's workers and their isolated trial processes, progress) under ThreadSanitizer:
# clang with LLVM's libomp and its TSan annotations (Archer); g++'s libgomp is not annotated and
# gives false reports. Any report fails the run. The trajectory task's batch test covers the
# threads' segment memos (thread-local, problems/src/trajectory_problem.cc).
TSAN_TESTS ?= Evaluator.*:Problem.Batch*:RunExperiment*:Progress.*:GridTrajectoryProblem.EvaluateAllocatesNothingAndIsThreadSafe
tsan: setup
	CXX=$(CLANG_CXX) cmake -S . -B $(TSAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DTRAJBENCH_TSAN=ON -DTRAJBENCH_BUILD_BENCHMARKS=OFF -DTRAJBENCH_TEST_INSTALL=OFF $(CMAKE_FLAGS)
	cmake --build $(TSAN_BUILD) -j $(JOBS) --target trajbench_tests
	TSAN_OPTIONS="halt_on_error=1 ignore_noninstrumented_modules=1" \
	  OMP_TOOL_LIBRARIES=$$(dirname $$(readlink -f $$(command -v $(CLANG_CXX))))/../lib/libarcher.so \
	  $(TSAN_BUILD)/tests/trajbench_tests --gtest_filter='$(TSAN_TESTS)'
# Recomputes the committed reference optima (docs/references.md) at the tasks' default
# options; commit the JSON files it writes (the tasks' best_known_value comes from them). Each
# UB starts from the best points of the archive's and the quick baseline's trials too.
REFERENCE_FOLDERS = experiments/baselines/paper-quick experiments/archive/trajbench-v1@quick \
  experiments/archive/trajbench-v1@full
references: build
	$(BUILD)/apps/trajbench reference delta2d --time-limit 120 --improve-from $(REFERENCE_FOLDERS) -o problems/references/delta2d.json
	$(BUILD)/apps/trajbench reference maze2d --time-limit 120 --improve-from $(REFERENCE_FOLDERS) -o problems/references/maze2d.json
	$(BUILD)/apps/trajbench reference delta3d --time-limit 580 --threads 1 --improve-from $(REFERENCE_FOLDERS) -o problems/references/delta3d.json
	$(BUILD)/apps/trajbench reference maze3d --time-limit 580 --threads 1 --improve-from $(REFERENCE_FOLDERS) -o problems/references/maze3d.json
	scripts/suite_references.sh $(BUILD) experiments/suites/trajbench-v1.json $(REFERENCE_FOLDERS)
	cmake --build $(BUILD) -j $(JOBS)

# The user guide (docs/, mkdocs.yml) as a static site in build/docs; warnings are errors.
docs: setup
	mkdocs build --strict --site-dir build/docs

# Every page of build/docs opened in headless Chromium: fails when a page does not load or an
# image or internal link does not resolve (scripts/docs_check.py).
docs-check: docs
	/usr/bin/python3 scripts/docs_check.py build/docs

# The suite's archive (docs/where-it-stands.md): every algorithm of trajbench-v1 at the quick and
# the full scale, rerun and packed into experiments/archive/; commit what it writes. A change
# that alters results must refresh it in the same commit (the ctest archive_check fails until).
archive: build
	nice -n 5 bash scripts/make_archive.sh $(BUILD)

bench: build
	$(BUILD)/bench/trajbench_bench

# The readers' scale (docs/performance.md): report's wall time and peak memory on 10^5 trials in
# one cell and 10^6 over 100 cells; the folders are made once, in /tmp/trajbench-reader-scale.
reader-scale: build
	TRAJBENCH=$(BUILD)/apps/trajbench nice -n 5 bash bench/reader_scale.sh

# The generated reference pages (docs/reference/: cli.md, problems.md, algorithms.md, spec.md),
# rewritten from the built program's --help and `list ... --json`; ctest's
# docs.reference_is_current fails while a committed page differs from them.
reference-docs: build
	/usr/bin/python3 scripts/gen_reference.py --trajbench $(BUILD)/apps/trajbench --out docs/reference

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

setup:
	bash scripts/setup.sh

format:
	find core problems reference algorithms harness results apps tests bench python \
	  -name '*.h' -o -name '*.cc' | xargs clang-format -i

clean:
	rm -rf build
