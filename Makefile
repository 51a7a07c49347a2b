# Pedis: the two commands are `make run` and `make test`.
BUILD_DIR ?= build
CMAKE_FLAGS ?=
JOBS ?= $(shell nproc)
# ccache hits across clones: paths below the checkout's parent are hashed relative to it.
export CCACHE_BASEDIR ?= $(abspath $(CURDIR)/..)

.PHONY: all deps configure build run test package screenshots clean format fuzz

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

# Issue 18 part 2: each io/formats parser under libFuzzer (clang, ASan, UBSan) for FUZZ_SECONDS,
# in its own build folder, over a copy of its seed corpus (tests/fuzz/corpus/<format>). Crashes
# are written to $(FUZZ_BUILD_DIR)/crash-<format>-*: add each to the corpus as a regression file.
FUZZ_SECONDS ?= 60
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_FORMATS ?= ply pcd stl obj
fuzz: deps
	@if [ ! -f $(FUZZ_BUILD_DIR)/build.ninja ]; then \
	  cmake -S . -B $(FUZZ_BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DPEDIS_FUZZ=ON $(CMAKE_FLAGS) || exit 1; \
	fi
	cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS) --target $(addprefix fuzz_,$(FUZZ_FORMATS))
	@for f in $(FUZZ_FORMATS); do \
	  rm -rf $(FUZZ_BUILD_DIR)/corpus/$$f && mkdir -p $(FUZZ_BUILD_DIR)/corpus/$$f && \
	  cp tests/fuzz/corpus/$$f/* $(FUZZ_BUILD_DIR)/corpus/$$f/ && \
	  echo "make fuzz: $$f for $(FUZZ_SECONDS) s" && \
	  $(FUZZ_BUILD_DIR)/tests/fuzz_$$f -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -timeout=10 \
	    -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD_DIR)/crash-$$f- $(FUZZ_BUILD_DIR)/corpus/$$f || exit 1; \
	done

# The README's pictures of each workflow, drawn under Xvfb from simulated captures.
screenshots: build
	bash tools/docs/screenshots.sh $(BUILD_DIR) docs

package: build
	cd $(BUILD_DIR) && cpack -G DEB

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD_DIR)
