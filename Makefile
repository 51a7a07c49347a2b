# Pedis: the two commands are `make run` and `make test`.
BUILD_DIR ?= build
CMAKE_FLAGS ?=
JOBS ?= $(shell nproc)
# ccache hits across clones: paths below the checkout's parent are hashed relative to it.
export CCACHE_BASEDIR ?= $(abspath $(CURDIR)/..)

.PHONY: all deps configure build run test package screenshots clean format

all: build

deps:
	@bash packaging/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD_DIR)/build.ninja ]; then \
	  cmake --preset release -B $(BUILD_DIR) $(CMAKE_FLAGS); \
	fi

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Opens the workstation on a simulated four-camera RGB-D capture (written once, with its ground
# truth, to $(RUN_SESSION)); with no display, runs the same pipeline headless through pedis-cli.
RUN_SESSION ?= $(BUILD_DIR)/run-session
run: build
	@if [ ! -f $(RUN_SESSION)/session.json ]; then \
	  echo "make run: simulating a capture of both feet (no camera needed) into $(RUN_SESSION)"; \
	  $(BUILD_DIR)/app/pedis-cli simulate foot-rgbd --out $(RUN_SESSION) --seed 1 || exit 1; \
	fi
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(BUILD_DIR)/app/pedis $(RUN_SESSION); \
	else \
	  echo "make run: no display (DISPLAY and WAYLAND_DISPLAY are unset), so the GUI cannot open;"; \
	  echo "make run: running the same foot pipeline headless instead (pedis-cli run foot)."; \
	  $(BUILD_DIR)/app/pedis-cli run foot --session $(RUN_SESSION) --snapshot $(RUN_SESSION)/snapshot.png; \
	fi

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure --timeout 600 -j 2

# The README's pictures of each workflow, drawn under Xvfb from simulated captures.
screenshots: build
	bash tools/docs/screenshots.sh $(BUILD_DIR) docs

package: build
	cd $(BUILD_DIR) && cpack -G DEB

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD_DIR)
