# Quick start: `make demo` and `make test`. Everything builds in build/ (CMake, Release);
# the program lands at build/bin/fibtree.
BUILD_DIR ?= build
JOBS ?= 2
FIBTREE := $(BUILD_DIR)/bin/fibtree

.PHONY: deps configure build demo test test-sanitize bench clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release > /dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	@mkdir -p demo
	$(FIBTREE) solve disks-in-crossing --seed 1 --output demo/result.json --svg demo/result.svg

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

clean:
	rm -rf $(BUILD_DIR) demo
