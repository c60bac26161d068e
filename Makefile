# Common tasks. Everything is CMake underneath; this file only wraps it.
#   make              host build (core, SITL, tests, bench) in build/
#   make test         the whole test suite: host, ASan+UBSan, Cortex-A8 under qemu
#   make paper        the main job: the paper's scenario, NTSMC vs SVNTSMC, logs, plots, table
#   make sitl         the host simulator only
#   make target       cross-build the airborne code and its tests for the Cortex-A8
#   make target-test  run the cross-built tests under qemu-arm
#   make bench        step-cost benchmark
#   make bench-sitl   simulator throughput: smc_mc runs/s, smc_sitl x real time, against the Python reference
#   make mc           Monte Carlo robustness campaign and its report
#   make tune         tune every law's gains (docs/TUNING.md), into $(OUT)/tune
#   make tuning-report  held-out tables of docs/TUNING.md at five aero scales, into $(OUT)/tuning
#   make identify-demo  SITL Monte Carlo: fly the identification manoeuvre, identify, design (docs/TUNING.md 1)
#   make fuzz         libFuzzer runs of the step function and the scenario parser
#   make install PAPARAZZI_HOME=/path/to/paparazzi
#   make ppz-build    real Paparazzi: ap and nps firmware of the example airframes
#                     (vendored Paparazzi in build-ppz/ unless PAPARAZZI_HOME is given)
#   make nps-test     NPS flights of the free-flight airframe, every law vs int_quat and INDI
#   make nps-campaign randomized paired NPS campaign (RUNS, SEED, CONTROLLERS, NPS_JOBS, SHARD)
#   make nps-tune     NPS: tune smc_dob, ismc, indi_simple and indi the same way (conf/nps_tuned.json)
#                     (NPS_SHORT=1: the short version CI runs)
#   make nps-identify NPS: wrong airframe, identification manoeuvre, identify, regenerate, step plan (docs/TUNING.md 1)

BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_ARM  ?= build-arm
OUT        ?= out
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE      ?= cmake
CTEST      ?= ctest
# A Python that has matplotlib (Debian's python3-matplotlib lives in /usr/bin/python3).
PYTHON     ?= $(shell for p in python3 /usr/bin/python3; do $$p -c 'import matplotlib' >/dev/null 2>&1 && { echo $$p; break; }; done)
# ppz-build / nps-test use a user's PAPARAZZI_HOME only when it was given
PPZ_HOME_ENV := $(if $(filter environment command%,$(origin PAPARAZZI_HOME)),PAPARAZZI_HOME=$(PAPARAZZI_HOME),-u PAPARAZZI_HOME)
PAPARAZZI_HOME ?= $(abspath ../shared/paparazzi)
export PAPARAZZI_HOME

.PHONY: ppz-build nps-test nps-identify nps-campaign nps-tune identify-demo
.PHONY: all build params test test-host test-asan paper sitl target target-test bench bench-sitl mc tune tuning-report fuzz install clean
.PHONY: test-campaign docs-tables docs-figures

all: build

$(BUILD)/CMakeCache.txt:
	$(CMAKE) -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: $(BUILD)/CMakeCache.txt
	$(CMAKE) --build $(BUILD) -j $(JOBS)

sitl: build

# Regenerate the committed texts of the gains' table (smc_params.def):
# smc_params_airframe.h and the gains table of docs/spec/SITL_INTERFACE.md.
params: $(BUILD)/CMakeCache.txt
	$(CMAKE) --build $(BUILD) --target smc_params_gen -j $(JOBS)
	$(BUILD)/sw/tools/smc_params_gen write .

test: test-host test-asan target-test

# the campaign tables' reruns (CTest label campaign, several CPU minutes each) are
# test-campaign's, not test-host's
test-host: build
	cd $(BUILD) && $(CTEST) --output-on-failure -j $(JOBS) -LE campaign

test-campaign: build
	cd $(BUILD) && $(CTEST) --output-on-failure -L campaign

$(BUILD_ASAN)/CMakeCache.txt:
	$(CMAKE) -S . -B $(BUILD_ASAN) -DCMAKE_BUILD_TYPE=Debug -DSMC_SANITIZE=ON

test-asan: $(BUILD_ASAN)/CMakeCache.txt
	$(CMAKE) --build $(BUILD_ASAN) -j $(JOBS)
	cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 $(CTEST) --output-on-failure -j $(JOBS) -LE slow

paper: build
	PYTHON="$(PYTHON)" scripts/paper.sh $(BUILD) $(OUT)

$(BUILD_ARM)/CMakeCache.txt:
	$(CMAKE) -S . -B $(BUILD_ARM) -DCMAKE_TOOLCHAIN_FILE=cmake/arm-linux-gnueabihf.cmake -DCMAKE_BUILD_TYPE=RelWithDebInfo

target: $(BUILD_ARM)/CMakeCache.txt
	$(CMAKE) --build $(BUILD_ARM) -j $(JOBS)

target-test:
	@if command -v arm-linux-gnueabihf-gcc >/dev/null 2>&1 && command -v qemu-arm-static >/dev/null 2>&1; then \
	  $(MAKE) target && cd $(BUILD_ARM) && $(CTEST) --output-on-failure -j $(JOBS); \
	else \
	  echo "target-test: arm-linux-gnueabihf-gcc or qemu-arm-static missing (scripts/install_deps.sh installs them)"; exit 1; \
	fi

bench: build
	$(BUILD)/bench/smc_bench

bench-sitl: build
	scripts/bench_sitl.sh $(BUILD) $(JOBS)

mc: build
	PYTHON="$(PYTHON)" scripts/mc.sh $(BUILD) $(OUT)/mc

tune: build
	PYTHON="$(PYTHON)" scripts/tune.sh $(BUILD) $(OUT)/tune

tuning-report: build
	PYTHON="$(PYTHON)" scripts/tuning_report.sh $(BUILD) $(OUT)/tuning

# the docs' generated blocks from the committed summaries (no campaign run)
docs-tables:
	/usr/bin/python3 tools/docs_tables.py

# every campaign figure of the docs: summaries, fault and tuning tables, then the blocks
docs-figures: build
	scripts/docs_figures.sh $(BUILD) $(OUT)

identify-demo: build
	$(PYTHON) tools/identify_demo.py --sitl $(BUILD)/sw/sitl/smc_sitl --out $(OUT)/identify --n 40 --n-eval 20 --check

fuzz:
	scripts/fuzz.sh 60

install:
	scripts/install_paparazzi.sh "$(PAPARAZZI_HOME)"

ppz-build:
	env $(PPZ_HOME_ENV) JOBS=$(JOBS) scripts/ppz_build.sh

nps-test:
	env $(PPZ_HOME_ENV) NPS_SHORT=$(NPS_SHORT) PYTHON="$(PYTHON)" scripts/nps_test.sh $(OUT)/nps

nps-identify:
	env $(PPZ_HOME_ENV) PYTHON="$(PYTHON)" scripts/nps_identify.sh $(OUT)/nps_identify
# randomized paired NPS campaign: make nps-campaign RUNS=200 SEED=1 CONTROLLERS="smc_dob indi_simple"
RUNS ?= 200
SEED ?= 1
nps-campaign:
	env $(PPZ_HOME_ENV) RUNS=$(RUNS) SEED=$(SEED) $(if $(CONTROLLERS),CONTROLLERS="$(CONTROLLERS)") \
	  $(if $(NPS_JOBS),JOBS=$(NPS_JOBS)) $(if $(SHARD),SHARD=$(SHARD)) $(if $(NOMINAL),NOMINAL=$(NOMINAL)) \
	  PYTHON="$(PYTHON)" scripts/nps_campaign.sh $(OUT)/nps_campaign
# the same CMA-ES and budget for smc_dob, ismc, indi_simple and indi on training draws: conf/nps_tuned.json
nps-tune:
	env $(PPZ_HOME_ENV) $(if $(NPS_JOBS),JOBS=$(NPS_JOBS)) PYTHON="$(PYTHON)" scripts/nps_tune.sh $(OUT)/nps_tune

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_ARM)
