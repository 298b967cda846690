# The two commands of the README: `make demo` and `make test`. Both install any missing Debian
# package first (scripts/install_deps.sh), then configure Release into build/ and build.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-sanitize fuzz bench study study-slurm clean

all: build

deps:
	@bash scripts/install_deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > $(BUILD_DIR).configure.log 2>&1 \
	  || (cat $(BUILD_DIR).configure.log; exit 1)

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	@$(BUILD_DIR)/bin/compare --controllers shipped,apf,ompl --maps suite --episodes 40 --out $(BUILD_DIR)/demo

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer, in its own build folder.
# tests/sanitizers.supp lists the suppressions, each with its reason.
SAN_DIR ?= build-sanitize
test-sanitize: deps
	@cmake -S . -B $(SAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFB_SANITIZE=ON -DFB_BUILD_BENCH=OFF > $(SAN_DIR).configure.log 2>&1 \
	  || (cat $(SAN_DIR).configure.log; exit 1)
	@cmake --build $(SAN_DIR) -j $(JOBS)
	@cd $(SAN_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_odr_violation=0 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(CURDIR)/tests/ubsan.supp \
	  ctest --output-on-failure -j $(JOBS)

# libFuzzer on the map and model-file loaders and the checkpoint resume (clang), FUZZ_SECONDS each, from the committed
# corpus in fuzz/corpus/; new inputs go to build-fuzz/corpus/, crashes to build-fuzz/findings/.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	@CXX=clang++ cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFB_FUZZ=ON -DFB_WERROR=OFF \
	  -DFB_BUILD_TESTS=OFF -DFB_BUILD_BENCH=OFF > $(FUZZ_DIR).configure.log 2>&1 || (cat $(FUZZ_DIR).configure.log; exit 1)
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_map fuzz_model fuzz_checkpoint
	@bash scripts/fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

# The paper's study (scripts/study.py): every compare run of docs/study.md, merged into
# data/results/study.json. About 35 minutes on 2 cores; an interrupted study continues.
STUDY_SEEDS ?= 1,2,3
study: build
	@python3 scripts/study.py --seeds $(STUDY_SEEDS)

# The same study as Slurm job arrays (one task per training or compare group) and a dependent
# merge, written to build/study/slurm and submitted when sbatch exists.
study-slurm: build
	@python3 scripts/study.py --seeds $(STUDY_SEEDS) --slurm build/study/slurm

bench: build
	@$(BUILD_DIR)/bin/bench_world
	@$(BUILD_DIR)/bin/bench_learning
	@$(BUILD_DIR)/bin/bench_planning

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR).configure.log
