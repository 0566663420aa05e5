# One-command entry points. `make test` and `make demo` install what is missing from Debian's
# packages (as root, after apt-get update), configure, build and run.
BUILD_DIR ?= build
JOBS ?= 2
DEBIAN_PACKAGES := build-essential cmake libeigen3-dev libmujoco-dev libqhull-dev libgl-dev \
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libglfw3-dev \
  libegl1-mesa-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri ffmpeg xvfb xdotool imagemagick \
  python3-matplotlib clang libclang-rt-14-dev slurm-wlm munge python3-distributed \
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest \
  cyclonedds-dev cyclonedds-tools python3-yaml
SANITIZE_DIR ?= build-asan
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := qp_solver scenario_loader qp_file envelope_loader
# Sanitizer and fuzz builds: -O1 with debug info, only the targets they run.
DEBUG_O1 := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g"
export ASAN_OPTIONS ?= abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS ?= abort_on_error=1:print_stacktrace=1

.PHONY: all deps configure build test demo bench docs results sanitize fuzz clean

all: build

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  if [ "$$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi; \
	  $$SUDO apt-get update && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y --no-install-recommends $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

demo: build
	$(BUILD_DIR)/cmpc run scenarios/demo.yaml --out out/demo --plots
	@echo "demo outputs: out/demo/ (log.csv, summary.json, plots/*.png)"

bench: build
	$(BUILD_DIR)/cmpc bench

# The key tables of docs/ (scenario, robot and controller files) from what the binary prints
# (tools/gen_docs.py; the test cli.docs_generated fails when they differ).
docs: build
	/usr/bin/python3 tools/gen_docs.py --cmpc $(BUILD_DIR)/cmpc

# Every published figure re-run and rewritten in docs/results.md, README.md and the docs pages
# (tools/results.py; 36 minutes on a quiet 2-core machine, 25 of them the envelopes; not part of `make test`).
# RESULTS_ONLY=suite,bench runs some of the parts: envelope, friction, suite, estimator, sweeps, bench, horizons, operator, robots.
RESULTS_ONLY ?= envelope,friction,suite,estimator,sweeps,bench,horizons,operator,robots
results: build
	/usr/bin/python3 tools/results.py --cmpc $(BUILD_DIR)/cmpc --only $(RESULTS_ONLY)

# ASan + UBSan: the unit tests (the controller library's and the simulation's), a short trot and the
# forced-fault CLI test.
sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) $(DEBUG_O1) -DCMPC_SANITIZE=ON
	cmake --build $(SANITIZE_DIR) -j $(JOBS) --target cmpc cmpc_core_tests cmpc_tests
	$(SANITIZE_DIR)/cmpc_core_tests --gtest_brief=1
	$(SANITIZE_DIR)/cmpc_tests --gtest_brief=1 --gtest_filter='-Render.*'
	@# Mesa's EGL/OSMesa stack (dlopen'ed, then unloaded) leaks a few strdup/calloc blocks at exit
	@# that LeakSanitizer can only attribute to <unknown module>: the render tests run without it.
	ASAN_OPTIONS=detect_leaks=0 $(SANITIZE_DIR)/cmpc_tests --gtest_brief=1 --gtest_filter='Render.*'
	$(SANITIZE_DIR)/cmpc run scenarios/trot_forward.yaml --out $(SANITIZE_DIR)/scenario-out --log-hz 50 \
	  --set duration_s=5 --set 'expect.windows[0].from_s=4.5' --set 'expect.windows[0].to_s=5'
	bash tests/cli/rel_faults.sh $(SANITIZE_DIR)/cmpc

# libFuzzer (clang): FUZZ_SECONDS per target, from the seed corpus in fuzz/corpus/<target>/.
# Strict (CMPC_FUZZ_STRICT=1): an exception other than YamlError escaping the scenario loader, or a
# yaml-cpp exception only its last resort translated, is a finding too (FUZZ_STRICT=0 to relax).
FUZZ_STRICT ?= 1
fuzz: deps
	cmake -S . -B $(FUZZ_DIR) $(DEBUG_O1) -DCMAKE_CXX_COMPILER=clang++ -DCMPC_FUZZ=ON
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	for t in $(FUZZ_TARGETS); do \
	  mkdir -p $(FUZZ_DIR)/corpus/$$t && \
	  CMPC_FUZZ_STRICT=$(FUZZ_STRICT) $(FUZZ_DIR)/fuzz/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
	    $(FUZZ_DIR)/corpus/$$t fuzz/corpus/$$t || exit 1; \
	done

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
