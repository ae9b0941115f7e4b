# Thin wrapper around CMake + Ninja. `make run` and `make test` are the quick start.
SANITIZE ?= 0
JOBS ?= $(shell nproc)
# The sanitizer builds are optimized (-O2 -g): unoptimized Eigen and SUNDIALS would make the
# tests tens of times slower (an access that -O2 removes is not checked; the rest is).
ifeq ($(SANITIZE),1)
  BUILD_DIR ?= build-sanitize
  CMAKE_FLAGS += -DFDI_SANITIZE=ON -DFDI_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
else
  BUILD_DIR ?= build
  CMAKE_FLAGS += -DCMAKE_BUILD_TYPE=Release
endif
FDIBENCH = $(BUILD_DIR)/cli/fdibench
OUT ?= out

.PHONY: deps configure build run test soak fuzz fuzz-build bench clean

deps:
	@bash scripts/install-deps.sh

$(BUILD_DIR)/build.ninja: CMakeLists.txt
	@cmake -S . -B $(BUILD_DIR) -G Ninja $(CMAKE_FLAGS) > /dev/null

configure: deps $(BUILD_DIR)/build.ninja

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The default job: the Van Eykeren & Chu reproduction campaign (scenarios/campaigns/van-eykeren-chu-table2.yaml).
# Run again, it resumes the stored campaign (a finished one is reprinted); FORCE=1 starts afresh.
# Then the figures (scripts/example-figures.sh): one example run per fault case, the DTP
# distribution and the tuning curves of EXAMPLE_ESTIMATOR, in $(OUT)/NAME-figures/; those newer
# than the database are kept. EXAMPLE_THRESHOLD is that estimator's T in its estimators file
# (scenarios/estimators/van-eykeren-chu.yaml: aekf at its default threshold, 10), drawn with its scores.
CAMPAIGN ?= scenarios/campaigns/van-eykeren-chu-table2.yaml
FORCE ?= 0
EXAMPLE_ESTIMATOR ?= aekf
EXAMPLE_THRESHOLD ?= 10
RUN_DB = $(OUT)/$(basename $(notdir $(CAMPAIGN))).db
run: build
	@mkdir -p $(OUT)
	$(FDIBENCH) run $(CAMPAIGN) --db $(RUN_DB) $(if $(filter 1,$(FORCE)),--force,--resume)
	@bash scripts/example-figures.sh $(FDIBENCH) $(RUN_DB) $(basename $(RUN_DB))-figures $(EXAMPLE_ESTIMATOR) $(EXAMPLE_THRESHOLD)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# Random kills: 20 SIGKILLs of a campaign (some inside a commit), of its shards and of a merge, each
# resumed, ending with the digest of an uninterrupted run (tests/soak/soak.sh; SOAK_SEED draws the moments).
SOAK_SEED ?= 1
soak: build
	@bash tests/soak/soak.sh $(FDIBENCH) --kills 20 --samples 1000 --seed $(SOAK_SEED)

# libFuzzer (tests/fuzz/): every file type's loader, the recorded CSV, the units and the results
# database, built with clang + ASan + UBSan in build-fuzz (clang-14 and libfuzzer-14-dev are
# installed here, not by the quick start). Each target runs FUZZ_RUNS executions (or FUZZ_SECONDS
# when set, whichever comes first; FUZZ_SEED fixes the mutations, as CI does); tests/fuzz/run.sh
# prints executions and findings per target and keeps the grown corpora in build-fuzz/fuzz-work/.
FUZZ_RUNS ?= 1000000
FUZZ_SECONDS ?= 0
FUZZ_SEED ?=
FUZZ_BUILD_DIR ?= build-fuzz
fuzz-build:
	@bash scripts/install-deps.sh fuzz
	@[ -f $(FUZZ_BUILD_DIR)/build.ninja ] || cmake -S . -B $(FUZZ_BUILD_DIR) -G Ninja -DFDI_FUZZ=ON \
	  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFDI_BUILD_BENCH=OFF > /dev/null
	@cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS)

fuzz: fuzz-build
	@bash tests/fuzz/run.sh $(FUZZ_BUILD_DIR) --runs $(FUZZ_RUNS) --seconds $(FUZZ_SECONDS) $(if $(FUZZ_SEED),--seed $(FUZZ_SEED))

bench: build
	$(BUILD_DIR)/bench/fdibench_bench

clean:
	rm -rf build build-sanitize build-fuzz
