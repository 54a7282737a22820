# Thin wrapper around CMake: the README's two commands.
#   make demo   install what is missing, build, run the demo case into out/demo/
#   make test   install what is missing, build, run every test through ctest
# Other targets: deps, build, bench, real-case, cost-vs-size, runtime-error, asan-test, validation,
# validation-report, validation-event, layers, clean.
#   make runtime-error          run time against error: table and plot in out/runtime-error/ (hours)
#   make runtime-error QUICK=1  the same pipeline on a tiny sweep (a minute or two), into out/runtime-error-quick/

MAKEFLAGS += --no-print-directory

BUILD   ?= build/release
PRESET  ?= release
JOBS    ?= $(shell nproc)
BIN      = $(BUILD)/bin

# Debian packages the build and the tools need (CMake find modules/configs);
# python3-paraview gives pvbatch, with which the tests open the .xdmf files
# in ParaView's own readers (no display needed); slurm-wlm and munge for the
# test that runs an ensemble on a private Slurm; FreeType and DejaVu for
# icerender's text.
DEB_PACKAGES = cmake g++ make pkg-config libeigen3-dev libcgal-dev libgmp-dev libmpfr-dev \
  libosmesa6-dev libcli11-dev nlohmann-json3-dev libhdf5-dev catch2 libpng-dev \
  libbenchmark-dev gnuplot-nox ffmpeg python3 python3-paraview slurm-wlm munge \
  libfreetype-dev fonts-dejavu-core

.PHONY: all deps configure build demo test bench real-case cost-vs-size runtime-error asan-test validation validation-report validation-event layers clean

all: build

deps:
	@missing=""; for p in $(DEB_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -n "$$missing" ]; then \
	  if [ "$$(id -u)" = 0 ]; then \
	    echo "installing:$$missing"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing >/dev/null || exit 1; \
	  else \
	    echo "missing packages; run as root:  apt-get install -y$$missing"; exit 1; \
	  fi; \
	fi

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@bash cases/demo/run.sh $(BIN) out/demo

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	@bash tests/bench/run.sh $(BUILD)/bench

# The real-case benchmark scenes (checkpoints of the validation case at
# L = 2, 7.35, 11.29 m; the first made in about 10 min, the others from the
# repository's history) timed per stage on 1 and 2 threads, interleaved:
# tests/bench/real_case.sh, results in out/real-case/.
real-case: build
	@BIN=$(BIN) BENCH=$(BUILD)/bench bash tests/bench/real_case.sh

# Cost against size: the validation case at 1 422, 3 500 and 9 000 elements
# from t = 0 to 2 s on 1 and 2 threads (tests/bench/cost_vs_size.sh, out/cost-vs-size/).
cost-vs-size: build
	@BIN=$(BIN) bash tests/bench/cost_vs_size.sh

# Run time against error (tests/bench/runtime_error.sh, docs/performance.md):
# the analytic cases and the Saarinen case to L = 2 m on three seeds at a
# sweep of time step, element size and skin; the Saarinen runs are kept in
# cases/saarinen2000/runtime-error/ (committed: the sweep resumes). QUICK=1: a tiny sweep.
QUICK ?=
runtime-error: build
	@QUICK=$(QUICK) BIN=$(BIN) BENCH=$(BUILD)/bench bash tests/bench/runtime_error.sh

# The Saarinen validation ensemble: run what is unfinished (hours per run,
# resumable, results in cases/saarinen2000/results/), then the report into
# out/validation/validation.md. validation-report: the report alone from the
# committed runs, in seconds (DOCS=1 also copies it to docs/validation.md).
# cases/saarinen2000/Makefile lists the variables, e.g.
#   make validation RUNS=e1422-s1 MINUTES=150 THREADS=1
#   make validation SCHEDULER=slurm [DRY_RUN=1]   on a Slurm cluster (docs/user-guide.md,
#                                                  "Running on a cluster")
validation: build
	@$(MAKE) -f cases/saarinen2000/Makefile BIN=$(BIN)

validation-report: build
	@$(MAKE) -f cases/saarinen2000/Makefile report BIN=$(BIN)

validation-event: build
	@$(MAKE) -f cases/saarinen2000/Makefile event BIN=$(BIN)

# The include graph runs one way (docs/architecture.md).
layers:
	@bash tests/layers.sh

asan-test:
	@$(MAKE) --no-print-directory test BUILD=build/asan PRESET=asan

clean:
	rm -rf build out
