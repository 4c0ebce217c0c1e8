# vislab: two commands do all the set-up.  `make run` opens the lab, `make test` runs every test.
# Both install missing Debian packages first (apt-get, through sudo when not root).

BUILD      ?= build
JOBS       ?= $(shell nproc 2>/dev/null || echo 2)
PACKAGES   := cmake g++ make pkg-config libglfw3-dev libimgui-dev libglm-dev doctest-dev python3-glad \
              libbenchmark-dev libfftw3-dev libtbb-dev nlohmann-json3-dev libcli11-dev libstb-dev \
              zlib1g-dev libgdcm-dev libmeshoptimizer-dev libopenmesh-dev libembree-dev python3-pil libxtst6 libavcodec-dev libavformat-dev libswscale-dev libasound2-dev xvfb xauth libgl1-mesa-dri \
              clang-format pybind11-dev python3-dev python3-numpy python3-pytest
SHELL      := /bin/bash
SUDO       := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

FUZZ_SECONDS ?= 20
FUZZERS    := npymem tf tf2d session preset shadertoy glsl stvol

.PHONY: all deps configure build run test format-check asan-suite bench bench-compare test-asan test-paraview fuzz clean

all: build

deps:
	@if command -v dpkg-query >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then \
	  missing=""; \
	  for p in $(PACKAGES); do \
	    dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'install ok installed' || missing="$$missing $$p"; \
	  done; \
	  if [ -n "$$missing" ]; then \
	    echo "installing:$$missing"; \
	    $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	  fi; \
	else \
	  echo "no apt-get here: install these packages (or their equivalents) yourself: $(PACKAGES)"; \
	fi

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	./$(BUILD)/bin/vislab

# ctest -V keeps every runner's output in <build>/ctest.log; the summaries (and any failure) are shown.
# `make test` runs the Release suite, then the same suite built with ASan + UBSan (the `asan` preset);
# SKIP_ASAN=1 leaves the second out.
define run_ctest
	@cd $(1) && set -o pipefail && ctest -V 2>&1 | tee ctest.log | \
	  grep -E '\[doctest\] (test cases|Status)|Test +#|tests passed|FAILED|ERROR:|error:.*NOT' ; \
	  status=$${PIPESTATUS[0]}; [ $$status -eq 0 ] || { echo "failures: see $(1)/ctest.log"; grep -B2 -A12 'ERROR:' ctest.log | head -80; }; exit $$status
endef

# Every C++ file of the project as .clang-format states it (tables.cpp's generated data is fenced off), and
# no function of app/, core/ or python/ longer than 79 lines.
format-check: deps
	@echo "== clang-format"
	@files=$$(git ls-files 'app/*.cpp' 'app/*.h' 'core/*.cpp' 'core/*.h' 'python/*.cpp' 'python/*.h' 'tests/*.cpp' 'tests/*.h'); \
	  clang-format --dry-run --Werror $$files || { echo "clang-format differs: run clang-format -i on the files above"; exit 1; }
	@echo "== function lengths (app/, core/ and python/ under 80 lines)"
	@python3 tools/function_lengths.py --max 79 app core python

test: format-check build
	@echo "== Release suite"
	$(call run_ctest,$(BUILD))
	@if command -v pvbatch >/dev/null 2>&1; then $(MAKE) --no-print-directory test-paraview; \
	  else echo "== ParaView hand-off: no pvbatch here (apt-get install paraview to run it)"; fi
ifneq ($(SKIP_ASAN),1)
	@$(MAKE) --no-print-directory asan-suite
endif

asan-suite:
	@echo "== AddressSanitizer + UndefinedBehaviorSanitizer suite (build-asan)"
	@cmake --preset asan > /dev/null
	@cmake --build build-asan -j $(JOBS) > build-asan.log 2>&1 || { tail -40 build-asan.log; exit 1; }
	$(call run_ctest,build-asan)

# A private X display (Mesa's llvmpipe) of the given size. -noreset: by default Xvfb resets itself when its last
# client disconnects, and a program that connects while it resets is refused ("bad X server connection"), or worse:
# 12 of 70 back-to-back `mpiexec -n 2 pvbatch` runs aborted or hung without it, none of 100 with it.
xvfb = xvfb-run -a -s "-screen 0 $(1)x24 -noreset"

bench: build
	@for b in $(BUILD)/bin/bench_*; do echo "== $$b"; $$b --benchmark_repetitions=5 --benchmark_report_aggregates_only=true; done

bench-compare: build
	tests/bench/isolines_vs_contourpy.py $(BUILD)/bin/vislab
	tests/bench/sample_vs_scipy.py $(BUILD)/bin/vislab
	tests/bench/load_vs_zcat.py $(BUILD)/bin/vislab
	$(call xvfb,1280x1024) tests/bench/raycast_vs_vtk.py $(BUILD)/bin/vislab
	$(call xvfb,1280x720) tests/bench/drag_fps.py $(BUILD)/bin/vislab
	tests/bench/extension_costs.py $(BUILD)/bin/vislab
	tests/bench/streamlines_vs_vtk.py $(BUILD)/bin/vislab
	tests/bench/lic_vs_numpy.py $(BUILD)/bin/vislab
	$(call xvfb,1280x720) tests/bench/vector_fps.py $(BUILD)/bin/vislab
	tests/bench/reload_latency.py $(BUILD)/bin/vislab
	$(call xvfb,1280x1024) tests/bench/large_volume_vs_vtk.py $(BUILD)/bin/vislab
	tests/bench/isosurface_vs_vtk.py $(BUILD)/bin/vislab
	$(call xvfb,1280x720) tests/bench/series_playback.py $(BUILD)/bin/vislab

test-asan: deps asan-suite

# The ParaView hand-off against ParaView itself (pvbatch from Debian's paraview package). Its Python modules
# (python3-paraview) conflict with python3-vtk9, the speed reference, so they are unpacked into the build folder
# (apt-get download + dpkg -x) and put on pvbatch's PYTHONPATH only.
PV_PYTHON := $(abspath $(BUILD))/paraview-python
PV_PATH   := $(PV_PYTHON)/usr/lib/python3/dist-packages
test-paraview: build
	@command -v pvbatch >/dev/null 2>&1 || { echo "test-paraview: no pvbatch (apt-get install paraview)"; exit 1; }
	@if [ ! -d $(PV_PATH)/paraview ]; then \
	  echo "== unpacking python3-paraview into $(PV_PYTHON)"; mkdir -p $(PV_PYTHON) && cd $(PV_PYTHON) && \
	  { apt-get download -q python3-paraview=$$(dpkg-query -W -f='$${Version}' paraview) >/dev/null 2>&1 || \
	    { echo "cannot download python3-paraview (apt-get download)"; exit 1; }; } && \
	  dpkg -x python3-paraview_*.deb . ; fi
	@echo "== ParaView presets: every preset ParaView ships, against its own lookup"
	PYTHONPATH=$(PV_PATH) pvbatch tests/paraview/presets_vs_paraview.py $(BUILD)/bin/vislab $(BUILD)/paraview-work
	@echo "== ParaView hand-off: the exported view in pvbatch (1 and 2 MPI ranks) against the lab's render"
	PYTHONPATH=$(PV_PATH) $(call xvfb,1280x1024) /usr/bin/python3 tests/paraview/export_vs_paraview.py $(BUILD)/bin/vislab \
	  $(BUILD)/paraview-work
	@echo "== ParaView keeps time: a .pvd read by ParaView, a keyframed movie through SaveAnimation against vislab animate"
	PYTHONPATH=$(PV_PATH) $(call xvfb,1280x1024) /usr/bin/python3 tests/paraview/series_vs_paraview.py $(BUILD)/bin/vislab \
	  $(BUILD)/paraview-work/series

# Every libFuzzer target for FUZZ_SECONDS each, from the seed corpus (tests/fuzz/corpus is made by
# fuzz_make_seeds; crashes land in build-fuzz/crashes/ and are kept as regression inputs in tests/fuzz/regressions).
fuzz: deps
	@command -v clang++ >/dev/null || $(SUDO) apt-get install -y -qq clang libclang-rt-14-dev
	cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
	  -DVISLAB_FUZZ=ON -DVISLAB_BUILD_APP=OFF -DVISLAB_BUILD_BENCH=OFF
	cmake --build build-fuzz -j $(JOBS)
	./build-fuzz/bin/fuzz_make_seeds build-fuzz/corpus
	@mkdir -p build-fuzz/crashes; for e in $$(./build-fuzz/bin/fuzz_make_seeds --formats); do \
	  echo "== fuzz_volume .$$e ($(FUZZ_SECONDS) s)"; mkdir -p build-fuzz/work/$$e; \
	  VISLAB_FUZZ_EXT=.$$e ./build-fuzz/bin/fuzz_volume -max_total_time=$(FUZZ_SECONDS) -max_len=4096 \
	    -rss_limit_mb=2048 -artifact_prefix=build-fuzz/crashes/$$e- build-fuzz/work/$$e build-fuzz/corpus/$$e \
	    tests/fuzz/regressions 2>&1 | tail -2 || exit 1; \
	done; for f in $(FUZZERS); do \
	  echo "== fuzz_$$f ($(FUZZ_SECONDS) s)"; mkdir -p build-fuzz/work/$$f; \
	  ./build-fuzz/bin/fuzz_$$f -max_total_time=$(FUZZ_SECONDS) -max_len=4096 -rss_limit_mb=2048 \
	    -artifact_prefix=build-fuzz/crashes/$$f- build-fuzz/work/$$f build-fuzz/corpus/$$f tests/fuzz/regressions 2>&1 | tail -2 || exit 1; \
	done

clean:
	rm -rf $(BUILD) build-asan build-debug
