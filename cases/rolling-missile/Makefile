# The rolling-missile study (docs/study.md): every run of study.toml for one preset, their
# sequential statics, the pictures and the report.
#
#   make -C cases/rolling-missile [PRESET=quick|local|paper] [-jN]   # everything, then the report
#   make -C cases/rolling-missile runs PRESET=local -j2    # the runs and statics alone
#   make -C cases/rolling-missile report PRESET=quick      # the report (remakes what it needs)
#   make -C cases/rolling-missile list PRESET=local        # the runs and their folders
#   make -C cases/rolling-missile publish PRESET=local     # the report copied to docs/study-local
#
# Products in out/PRESET/: RUN/case.toml (written from study.toml by scripts/study/
# write_cases.py, rewritten only when its text changes), RUN/out/ (that case's pipeline,
# ../pipeline.mk: plan, meshes, operators, the dual-time solve in solve/, and for the runs with
# statics the static solves in static/ and statics.csv), report/ (report.md, report.html,
# the plots, pictures and animation frames, tables.json).
#
# Every run is its own sub-make of ../pipeline.mk (its products are targets there, so a rerun
# redoes only what changed, and an interrupted solve resumes from its restart); -jN runs N
# jobs over all of them (make's job server), and each process gets cores / N threads
# (THREADS= overrides).
PRESET   ?= quick
STUDY    ?= out/$(PRESET)
PIPELINE := ../pipeline.mk
SCRIPTS  := ../../scripts/study
PYTHON   ?= /usr/bin/python3
CORES    ?= $(shell nproc 2>/dev/null || echo 1)
BIN      ?= ../../build/bin

make_jobs = $(if $(filter -j,$(MAKEFLAGS)),0,$(or $(lastword $(patsubst -j%,%,$(filter -j%,$(MAKEFLAGS)))),1))
threads = $(or $(THREADS),$(if $(filter 0,$(make_jobs)),1,$(shell j=$(make_jobs); t=$$(( $(CORES) / j )); [ $$t -ge 1 ] || t=1; echo $$t)))

.DELETE_ON_ERROR:
.PHONY: all runs report publish list clean FORCE

all: report

ifeq ($(filter clean,$(MAKECMDGOALS)),)
include $(STUDY)/runs.mk
endif

# The case files and the list of runs (GNU make re-reads runs.mk once it is remade).
$(STUDY)/runs.mk: study.toml $(SCRIPTS)/write_cases.py
	@$(PYTHON) $(SCRIPTS)/write_cases.py study.toml $(PRESET) $(STUDY)

SOLVES  := $(STUDY_RUNS:%=$(STUDY)/%/out/solve.txt)
STATICS := $(STUDY_STATIC_RUNS:%=$(STUDY)/%/out/statics.csv)

runs: $(SOLVES) $(STATICS)

# One sub-make per run: its solve, and its statics if it has them (one sub-make, so that the two
# never build the same mesh at once). Always entered: the pipeline decides what is out of date.
$(SOLVES): $(STUDY)/%/out/solve.txt: FORCE
	@$(MAKE) --no-print-directory -f $(PIPELINE) BIN=$(BIN) THREADS=$(threads) \
	    CASE=$(STUDY)/$*/case.toml OUT=$(STUDY)/$*/out STATIC_EVERY=$(STUDY_STATIC_EVERY) \
	    solve $(if $(filter $*,$(STUDY_STATIC_RUNS)),statics)
$(STATICS): $(STUDY)/%/out/statics.csv: $(STUDY)/%/out/solve.txt ;

# The pictures: headless VTK renders (python3-vtk9 under xvfb-run) of the snapshots.
$(STUDY)/report/pictures.json: $(SOLVES) $(STATICS) $(SCRIPTS)/pictures.py
	@mkdir -p $(STUDY)/report
	@xvfb-run -a -s "-screen 0 1280x1024x24" $(PYTHON) $(SCRIPTS)/pictures.py $(STUDY) $(STUDY)/report

$(STUDY)/report/report.md: $(SOLVES) $(STATICS) $(STUDY)/report/pictures.json \
                           $(SCRIPTS)/report.py $(SCRIPTS)/analysis.py $(SCRIPTS)/plots.py
	@$(PYTHON) $(SCRIPTS)/report.py $(STUDY) $(STUDY)/report

report: $(STUDY)/report/report.md

# The report's files for docs/ (the study's result): report.md and .html, tables.json, the
# plots and pictures, the animated GIF and the animation's first frame, which both report
# files show (the other frames stay in out/).
PUBLISH ?= ../../docs/study-$(PRESET)
publish: report
	@rm -rf $(PUBLISH) && mkdir -p $(PUBLISH)/animation
	@cp $(addprefix $(STUDY)/report/,report.md report.html tables.json animation.gif) \
	    $(STUDY)/report/*.png $(PUBLISH)/
	@cp $(STUDY)/report/animation/frame_000.png $(PUBLISH)/animation/
	@echo "publish: $(STUDY)/report -> $(PUBLISH) ($$(du -sh $(PUBLISH) | cut -f1))"

list:
	@for r in $(STUDY_RUNS); do \
	    case " $(STUDY_STATIC_RUNS) " in *" $$r "*) s=", with statics every $(STUDY_STATIC_EVERY) steps";; *) s="";; esac; \
	    echo "$$r: $(STUDY)/$$r/case.toml$$s"; done

FORCE:

clean:
	rm -rf $(STUDY)
