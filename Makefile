# One-command entry points. `make test` and `make demo` install what is missing from Debian's
# packages (as root, after apt-get update), configure, build and run.
BUILD_DIR ?= build
JOBS ?= 2
DEBIAN_PACKAGES := build-essential cmake libeigen3-dev libmujoco-dev libqhull-dev libgl-dev \
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libglfw3-dev \
  libegl1-mesa-dev libosmesa6-dev libegl-mesa0 libgl1-mesa-dri ffmpeg xvfb xdotool imagemagick \
  python3-matplotlib

.PHONY: all deps configure build test demo bench clean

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

clean:
	rm -rf $(BUILD_DIR)
