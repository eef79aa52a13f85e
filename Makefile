# Quick start: `make demo` and `make test`. Everything builds in build/ (CMake, Release);
# the program lands at build/bin/fibtree.
BUILD_DIR ?= build
JOBS ?= 2
FIBTREE := $(BUILD_DIR)/bin/fibtree

.PHONY: deps configure build demo test test-reference test-asan test-tsan test-slurm fuzz fuzz-long clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	@mkdir -p demo
	$(FIBTREE) solve disks-in-crossing --seed 1 --output demo/result.json --svg demo/result.svg

# The authors' mesh scenarios take minutes each (mesh-mesh checks): `make test-reference` runs them.
REFERENCE_SLOW := ReferenceMeshSlow

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) -E '$(REFERENCE_SLOW)'

test-reference: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j1 -R '$(REFERENCE_SLOW)'

# A one-node Slurm cluster (Debian's slurm-wlm, loopback, started and stopped by the script, as
# root) runs tests/data/campaigns/tiny.yaml as a 4-task array; the merge must equal an unsharded run.
test-slurm: build
	@bash scripts/install-deps.sh --slurm
	@bash scripts/slurm/test-slurm.sh $(FIBTREE)

# Sanitizer runs (CI runs both; the thousand-solve soak runs 1000 solves in Release, 200 under ASan
# and 100 under TSan, where each solve costs 10-30x): the whole suite under ASan+UBSan except the tests labelled slow
# (flat planners in 12-24 dimensions and the URDF scenarios' 30-96-DoF solves, minutes under
# instrumentation; the URDF code itself runs there through its unit and bad-input tests; the
# browser test's pages, whose generator runs there through the view bad-input and cap tests; the
# built-in task-space scenarios' 20- and 30-DoF arm solves and the one-arm wall solve (seconds in
# Release, past its 120 s limit under ASan once the arm root's share grew), whose IK and steering run
# there through the task-space unit tests; the forest swap and path-velocity vertex-budget solves; the two vertex-budget tail tests, tens of seconds of 32- and 24-DoF
# search in Release); the concurrency tests under TSan.
SLOW_TESTS := StructuralFlatSlow|StructuralUrdf|TheMeshMazeSolves|ReferenceMeshSlow|ViewInBrowser|BuiltInTaskScenarios.*SolvesAndChecks|WithinABudgetThePapersMode|PathVelocityDecomposition.SolvesAndChecks|TheThreeRobotForestSwap|TheSeedsThatStuckSolve|RouteWallsAndChildMarginsSolveTheSlowSeeds|FibrationRrtSolvesAnArmAtAWall|GoalPostureSchedules.ReachTheWalls|TheRootAloneSolvesTheCubeSwap|ARootWhoseSectionSearchFindsNoOrder|TheAirshipStallWithinABudget
CONCURRENCY_TESTS := TreeStore|Concurrent|Scheduler|Stop\.|Determinism|Parallel|OmplBridge.MotionValidatorMatches|MemoryLimit|VertexLimit|PrioritizedFallback.TwoFreeRunning|FallbackStall.TwoFreeRunning
# The executables that hold them: the TSan build builds only these (a Debug+TSan build of every test
# executable took minutes of CI for tests it never runs). The Release suite's
# Makefile.TsanTargetsHoldEveryTSanTest fails when a test above lives in an executable not listed here.
TSAN_TARGETS := fibtree cli_bad_input_test fallback_stall_test fibration_test limits_test nearest_test ompl_bridge_test \
  parallel_section_test parallel_test planner_test stop_token_test tails_test taskspace_test

# OMPL 1.5.2's QRRT never frees its bundle spaces (shared_ptr cycles inside OMPL's multilevel
# code), and they hold the problem fibtree handed it; its FMT leaks a motion and its states
# (allocated in FMT::solve) when the termination condition ends a solve early, as the 32-D test's
# limit does: the tests that run QRRT or a stopped FMT get every ASan and UBSan check except the
# leak check.
OMPL_QRRT_TESTS := Baselines.OmplQrrt|Baselines.QrrtSolves|Baselines.EachStops|Baselines.FmtRunsIn32Dimensions

test-asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DFIBTREE_SANITIZE=address -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-asan -j$(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 FIBTREE_SOAK_SOLVES=200 \
	  ctest --output-on-failure -j$(JOBS) -E '$(SLOW_TESTS)|$(OMPL_QRRT_TESTS)'
	@cd build-asan && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j$(JOBS) -R '$(OMPL_QRRT_TESTS)'

test-tsan: deps
	@cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DFIBTREE_SANITIZE=thread -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-tsan -j$(JOBS) --target $(TSAN_TARGETS)
	@cd build-tsan && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 FIBTREE_SOAK_SOLVES=100 \
	  ctest --output-on-failure -j$(JOBS) -R '$(CONCURRENCY_TESTS)'

# libFuzzer on the scenario loader (clang-14, ASan+UBSan) for FUZZ_SECONDS; seeds: the catalogue and
# the saved regressions; new corpus entries go to build-fuzz/corpus, crashes to build-fuzz/artifacts.
FUZZ_SECONDS ?= 60
FUZZ_FLAGS ?= -max_len=4096 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -print_final_stats=1
fuzz:
	@bash scripts/install-deps.sh --fuzz
	@cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DFIBTREE_FUZZ=ON \
	  -DFIBTREE_BUILD_TESTS=OFF -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-fuzz -j$(JOBS) --target fibtree_fuzz_scenario
	@mkdir -p build-fuzz/corpus build-fuzz/artifacts
	build-fuzz/bin/fibtree_fuzz_scenario -max_total_time=$(FUZZ_SECONDS) $(FUZZ_FLAGS) -dict=fuzz/scenario.dict \
	  -artifact_prefix=build-fuzz/artifacts/ build-fuzz/corpus scenarios/data tests/data/fuzz-regressions

# Long fuzzing runs: coverage instrumentation only (no ASan/UBSan), two forked workers.
fuzz-long:
	@bash scripts/install-deps.sh --fuzz
	@cmake -S . -B build-fuzz-fast -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DFIBTREE_FUZZ=ON \
	  -DFIBTREE_FUZZ_COVERAGE_ONLY=ON -DFIBTREE_BUILD_TESTS=OFF -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-fuzz-fast -j$(JOBS) --target fibtree_fuzz_scenario
	@mkdir -p build-fuzz-fast/corpus build-fuzz-fast/artifacts
	build-fuzz-fast/bin/fibtree_fuzz_scenario -fork=$(JOBS) -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -timeout=10 \
	  -dict=fuzz/scenario.dict -artifact_prefix=build-fuzz-fast/artifacts/ build-fuzz-fast/corpus scenarios/data \
	  tests/data/fuzz-regressions

clean:
	rm -rf $(BUILD_DIR) build-asan build-tsan build-fuzz build-fuzz-fast demo
