# Quick start: `make demo` and `make test`. Everything builds in build/ (CMake, Release);
# the program lands at build/bin/fibtree.
BUILD_DIR ?= build
JOBS ?= 2
FIBTREE := $(BUILD_DIR)/bin/fibtree

.PHONY: deps configure build demo test test-reference test-asan test-tsan clean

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

# Sanitizer runs (CI runs both): the whole suite under ASan+UBSan except the tests labelled slow
# (flat planners in 12-24 dimensions and the URDF scenarios' 30-96-DoF solves, minutes under
# instrumentation; the URDF code itself runs there through its unit and bad-input tests); the
# concurrency tests under TSan.
SLOW_TESTS := StructuralFlatSlow|StructuralUrdf|TheMeshMazeSolves|ReferenceMeshSlow
CONCURRENCY_TESTS := TreeStore|Concurrent|Scheduler|Stop\.|Determinism|Parallel|OmplBridge.MotionValidatorMatches

test-asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DFIBTREE_SANITIZE=address -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-asan -j$(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j$(JOBS) -E '$(SLOW_TESTS)'

test-tsan: deps
	@cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=Debug -DFIBTREE_SANITIZE=thread -DFIBTREE_BUILD_PERF=OFF > /dev/null
	@cmake --build build-tsan -j$(JOBS)
	@cd build-tsan && TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 FIBTREE_SOAK_SOLVES=100 \
	  ctest --output-on-failure -j$(JOBS) -R '$(CONCURRENCY_TESTS)'

clean:
	rm -rf $(BUILD_DIR) build-asan build-tsan demo
