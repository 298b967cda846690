# The two commands of the README: `make demo` and `make test`. Both install any missing Debian
# package first (scripts/install_deps.sh), then configure Release into build/ and build.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test bench study clean

all: build

deps:
	@bash scripts/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log 2>&1 \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@$(BUILD_DIR)/bin/compare --controllers dqn,apf,ompl --maps hard --episodes 100 --out $(BUILD_DIR)/demo

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The paper's study (scripts/study.py): every compare run of docs/RESULTS.md, merged into
# data/results/study.json. About 35 minutes on 2 cores; an interrupted study continues.
study: build
	@python3 scripts/study.py

bench: build
	@$(BUILD_DIR)/bin/bench_world
	@$(BUILD_DIR)/bin/bench_learning

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
