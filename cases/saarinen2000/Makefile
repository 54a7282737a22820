# The Saarinen (2000) validation ensemble and its report (docs/validation.md):
# the paper's nine runs (three element sizes x three tessellation seeds).
#
#   make validation                         from the top folder: run what is unfinished, then the report
#   make validation-report                  the report alone, from the committed runs (seconds)
#   make validation-report DOCS=1           ... and copy it into docs/ (docs/validation.md is this report)
#   make validation RUNS=e1422-s1 MINUTES=150 THREADS=1
#                                           one stretch of one run: 150 minutes, then its state is saved
#   make validation RESULTS=out/quick UNTIL=20
#                                           the first 20 s of each run, apart from the committed ones
#   make validation-event RUN=e1422-s1      the run's largest peak event as four pictures (the paper's
#                                           Figure 4) into RESULTS/RUN/event/, from the frames of its
#                                           stretches' run files in WORK (this machine only): event.py
#   make validation SCHEDULER=slurm [DRY_RUN=1]
#                                           on a Slurm cluster: an array job, one task per run,
#                                           and the report after it (cases/slurm/submit.sh)
#
# Each run is RESULTS/e<elements>-s<seed>/: record.csv (the F-L record so far),
# run.ckpt.h5 (its checkpoint while unfinished) and provenance.json. A run is
# continued from its checkpoint by the next make (on any machine, from a
# clone); commit RESULTS after each stretch. ensemble.sh does one stretch.
# Runs are independent targets: make -j2 runs two at once.
#
# Variables: RESULTS (this folder's results/), OUT (out/validation: the
# report, laid out as docs/), WORK (out/ensemble: the stretches' run files,
# with frames, on this machine only), BIN (build/release/bin), SIZES (element
# counts; 1422 2500 4400 are l = 5.3 h, 4.0 h and 3.0 h: docs/validation.md,
# "Discussion",
# says why), SEEDS (1 2 3), RUNS (default: every size and seed), UNTIL
# (simulated end [s]; empty: the case's 330 s), MINUTES (wall-time limit of
# a stretch; 0: none), THREADS (0: all cores), CASE, DISCUSSION (the
# report's hand-written last section; empty: none), SCHEDULER (empty: run
# here; slurm: submit; then THREADS is the CPUs per task, default 1, and
# submit.sh's variables apply: TIME, WARNING, SBATCH, SETUP, LOGS), DRY_RUN
# (with SCHEDULER=slurm: print the job scripts, submit nothing).

HERE    := $(dir $(lastword $(MAKEFILE_LIST)))
RESULTS ?= $(HERE)results
OUT     ?= out/validation
WORK    ?= out/ensemble
BIN     ?= build/release/bin
CASE    ?= $(HERE)case.json
SIZES   ?= 1422 2500 4400
SEEDS   ?= 1 2 3
RUNS    ?= $(foreach n,$(SIZES),$(foreach s,$(SEEDS),e$(n)-s$(s)))
UNTIL   ?=
MINUTES ?= 0
THREADS ?= 0
DOCS    ?=
DISCUSSION ?= $(HERE)discussion.md
SCHEDULER ?=
DRY_RUN ?=

.PHONY: all runs report event $(RUNS)

# The runs, then the report from what they left (also when some are unfinished).
# On Slurm the report is a job that waits for the runs' array job.
ifeq ($(SCHEDULER),)
all:
	@$(MAKE) -f $(HERE)Makefile runs
	@$(MAKE) -f $(HERE)Makefile report
else ifeq ($(SCHEDULER),slurm)
all:
	@printf '%s\n' $(RUNS) | JOB=validation CPUS=$(if $(filter-out 0,$(THREADS)),$(THREADS),1) \
	  BIN=$(BIN) RESULTS=$(RESULTS) WORK=$(WORK) CASE=$(CASE) UNTIL=$(UNTIL) \
	  REPORT="make -f $(abspath $(HERE)Makefile) report BIN=$(abspath $(BIN)) RESULTS=$(abspath $(RESULTS)) OUT=$(abspath $(OUT)) DISCUSSION=$(if $(DISCUSSION),$(abspath $(DISCUSSION))) DOCS=$(DOCS)" \
	  bash $(HERE)../slurm/submit.sh $(if $(DRY_RUN),--dry-run) -
else
all:
	@echo "validation: SCHEDULER must be empty (run here) or slurm, not '$(SCHEDULER)'" >&2; exit 1
endif

runs: $(RUNS)

$(RUNS):
	@BIN=$(BIN) RESULTS=$(RESULTS) WORK=$(WORK) CASE=$(CASE) UNTIL=$(UNTIL) \
	  bash $(HERE)ensemble.sh $@ $(MINUTES) $(THREADS)

# The figures are copied into docs/ without icefl's CSV and JSON outputs.
report:
	@python3 $(HERE)report.py $(RESULTS) $(OUT) $(BIN) $(DISCUSSION)
	@if [ -n "$(DOCS)" ]; then \
	  rm -rf docs/validation && cp -r $(OUT)/validation docs/validation && \
	  find docs/validation -type f ! -name '*.png' -delete && \
	  cp $(OUT)/validation.md docs/validation.md && echo "validation-report: copied into docs/"; fi

event:
	@[ -n "$(RUN)" ] || { echo "validation-event: say which run: RUN=e<elements>-s<seed>" >&2; exit 1; }
	@python3 $(HERE)event.py $(RESULTS) $(RUN) $(WORK) $(BIN)
