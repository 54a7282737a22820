# The validation report of the Saarinen (2000) case (docs/validation.md):
# the paper's nine runs (three element sizes x three tessellation seeds),
# each run's F-L record and a side view at its largest load, the ensemble
# envelope, and report.md comparing them with the paper.
#
#   make validation                          from the top folder: everything (days on 2 cores)
#   make validation SIZES=1422 SEEDS=1       one run
#   make validation OUT=out/quick UNTIL=20   the first 20 s of each run (keep quick looks apart: a
#                                            finished run is not run again)
#
# Variables: OUT (out/validation), BIN (build/release/bin), SIZES (element
# counts; 1422 36709 are the paper's coarsest and finest sheets, l = 5.3 h
# and 1.04 h; 4400 is l = 3 h, this toolkit's choice), SEEDS (1 2 3), UNTIL
# (simulated time [s]; empty: the case's 330 s), THREADS (0: all cores),
# LOWPASS (cutoff [Hz] of the F-L statistics; 1), CASE.
#
# Each run lives in $(OUT)/e<elements>_s<seed>/. A run that was stopped
# (Ctrl-C, or the machine) is continued from its checkpoint by the next
# make; only a finished run.h5 counts as done, so partial results never
# stand in for finished ones. A finished run is not redone when the case
# file changes (a run costs hours): use a new OUT, or delete the run's folder.

HERE    := $(dir $(lastword $(MAKEFILE_LIST)))
OUT     ?= out/validation
BIN     ?= build/release/bin
CASE    ?= $(HERE)case.json
SIZES   ?= 1422 4400 36709
SEEDS   ?= 1 2 3
UNTIL   ?=
THREADS ?= 0
LOWPASS ?= 1

ABS_BIN  := $(abspath $(BIN))
ABS_CASE := $(abspath $(CASE))
RUNS     := $(foreach n,$(SIZES),$(foreach s,$(SEEDS),$(OUT)/e$(n)_s$(s)))
UNTIL_OPT = $(if $(UNTIL),--until $(UNTIL))

.PHONY: report runs
.DELETE_ON_ERROR:

report: $(OUT)/report.md

runs: $(RUNS:%=%/run.h5)

# A run: continued from its checkpoint when one is there, else started.
# icesim writes run.h5.partial and renames it only when the run completes.
$(OUT)/%/run.h5:
	@mkdir -p $(@D)
	@stem=$*; n=$${stem%_s*}; n=$${n#e}; s=$${stem##*_s}; \
	cd $(@D) && if [ -f run.ckpt.h5 ] && [ -f run.h5.partial ]; then \
	  echo "validation: continuing $* from its checkpoint"; \
	  $(ABS_BIN)/icesim --resume run.ckpt.h5 --threads $(THREADS) $(UNTIL_OPT) -q; \
	else \
	  echo "validation: running $* ($$n elements, seed $$s)"; \
	  $(ABS_BIN)/icesim $(ABS_CASE) -o run.h5 --set mesh.elements=$$n --set mesh.seed=$$s \
	    --threads $(THREADS) $(UNTIL_OPT) -q; \
	fi

# The F-L record (low-pass, with its statistics, events and plot) and the
# unfiltered statistics.
$(OUT)/%/fl.stats.json: $(OUT)/%/run.h5
	@$(ABS_BIN)/icefl $< -o $(@D)/fl_raw.csv --stats >/dev/null
	@$(ABS_BIN)/icefl $< -o $(@D)/fl.csv --stats --events --lowpass $(LOWPASS) --plot $(@D)/fl.png >/dev/null

# A side view at the largest (filtered) load.
$(OUT)/%/max_load.png: $(OUT)/%/fl.stats.json
	@t=$$(sed -n 's/.*"max_F_time_s": *\([^,]*\),*/\1/p' $<); \
	$(ABS_BIN)/icerender $(@D)/run.h5 -o $@ --camera side --color fragment --time $$t --force -q

$(OUT)/envelope.csv: $(RUNS:%=%/run.h5)
	@$(ABS_BIN)/icefl envelope $^ -o $@ --lowpass $(LOWPASS) --plot $(OUT)/envelope.png >/dev/null

$(OUT)/report.md: $(OUT)/envelope.csv $(RUNS:%=%/fl.stats.json) $(RUNS:%=%/max_load.png) $(HERE)report.sh
	@bash $(HERE)report.sh $(OUT) $(LOWPASS) $(RUNS) > $@.tmp && mv $@.tmp $@ || { rm -f $@.tmp; exit 1; }
	@echo "validation: wrote $@"
