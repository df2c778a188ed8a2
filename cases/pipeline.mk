# The premeshed-motion pipeline, shared by every case with moving components. A case's
# Makefile sets what differs (at least nothing: CASE, OUT and BIN have defaults) and includes
# this file:
#
#     include ../pipeline.mk
#
# make -C cases/NAME -jN
#   1. out/steps.mk, out/plan.txt   `mesher plan`: every step's placement, the unique meshes,
#                                   the step -> mesh map, the operators (remade from the case
#                                   file; GNU make re-reads an included makefile it remade)
#   2. out/meshes/step_NNNN.cwm     one per unique mesh, built at its first step
#   3. out/operators/op_A_B.cwo     one per distinct pair of consecutive meshes (the
#                                   wrap-around pair of a periodic motion included)
#   4. out/summary.txt              steps, unique meshes, bytes per step, operator non-zeros,
#                                   swept cells per step; printed when it is (re)made
#   5. out/solve/                   the dual-time solve over the meshes and operators (`make
#                                   solve`): forces.csv, steps.csv, history.csv, averages.csv,
#                                   restart.cwr, the .pvd series; out/solve.txt, its summary
#                                   (wall time per step, the averaged loads), marks it done.
#                                   A solve stopped by Ctrl-C or SIGTERM wrote its restart, and
#                                   a rerun resumes from it (as from the last output.restart_every
#                                   restart after a crash) when it is newer than the case file,
#                                   the solver and the operators' summary; else it starts afresh.
#   6. out/static/step_NNNN/        the sequential statics (`make statics`): one steady solve
#      out/statics.csv              per static step NNNN, the airframe held where the run has it
#                                   at that step (`solver --static-step`, by the case's
#                                   [time.static] rules), each its own target on that step's
#                                   mesh; statics.csv gathers their final rows (cases/
#                                   statics-table.sh). STATIC_EVERY=K (default 1): every K-th
#                                   step of one period of the motion (PLAN_PERIOD_STEPS);
#                                   STATIC_STEPS="0 5 10" names the steps instead. The
#      out/static/steps.txt         list of the last sweep: statics.csv holds those steps only
#                                   (the folders of steps dropped from it stay on disk).
#
# Every product is one target with its true prerequisites (the case file, the surface files it
# names, the executable that makes it, and the meshes an operator maps between), and is
# written to a temporary file and renamed (the executables do it; the recipes here write
# .NAME.tmp and mv), so a make killed at any moment leaves no partial file that looks up to
# date. Logs go to out/logs/ (printed when a command fails).
#
# Cores. Each process runs TBB with --threads T, T = cores / N for make -jN (at least 1;
# N from MAKEFLAGS, which make sets inside recipes), so that N x T <= cores: -j1 gives one
# process all cores, -j2 on 2 cores gives two single-threaded processes. `make -j` (no limit)
# gives T = 1. THREADS=T overrides it; CORES=C overrides the core count (nproc). The one
# exception is the base mesh of DIFFERENCES=yes: nothing else can run while it is built (every
# other product depends on it), so it runs with all the cores (T = cores, or THREADS).
#
# Variables: BIN (the executables' folder), MESHER, REMAP (another remap, e.g. a stand-in
# script for testing the rules), CASE, OUT, THREADS, CORES, DIFFERENCES=yes|no (default yes:
# every mesh but the base, PLAN_BASE, is stored as its difference from it, mesher --base; remap
# and the solver read either form; no: every mesh stored whole), SWEPT=conservative|paper
# (default conservative: remap's swept-cell treatment; paper passes --paper-swept-cells, the
# method paper's non-conservative approximation, whose conservation defect the summary reports).

BIN         ?= ../../build/bin
MESHER      ?= $(BIN)/mesher
REMAP       ?= $(BIN)/remap
SOLVER      ?= $(BIN)/solver
CASE        ?= case.toml
OUT         ?= out
DIFFERENCES ?= yes
SWEPT       ?= conservative
CORES       ?= $(shell nproc 2>/dev/null || echo 1)

# make's job count: from MAKEFLAGS as make sets it for recipes (-jN; a bare -j is unlimited: 0).
make_jobs = $(if $(filter -j,$(MAKEFLAGS)),0,$(or $(lastword $(patsubst -j%,%,$(filter -j%,$(MAKEFLAGS)))),1))
threads = $(or $(THREADS),$(if $(filter 0,$(make_jobs)),1,$(shell j=$(make_jobs); t=$$(( $(CORES) / j )); [ $$t -ge 1 ] || t=1; echo $$t)))

PIPELINE_DIR := $(dir $(lastword $(MAKEFILE_LIST)))
SUMMARY_SCRIPT := $(PIPELINE_DIR)pipeline-summary.sh
STATICS_SCRIPT := $(PIPELINE_DIR)statics-table.sh
SOLVE_SUMMARY_SCRIPT := $(PIPELINE_DIR)solve-summary.sh

.DELETE_ON_ERROR:
.SECONDEXPANSION:
.PHONY: all plan meshes operators summary solve statics clean FORCE

all: $(OUT)/solve.txt

# 1. The plan.
$(OUT)/steps.mk $(OUT)/plan.txt &: $(CASE) $(MESHER)
	@mkdir -p $(OUT)
	$(MESHER) -q plan $(CASE) -o $(OUT)/steps.mk --summary $(OUT)/plan.txt

ifeq ($(filter clean,$(MAKECMDGOALS)),)
include $(OUT)/steps.mk
# How meshes are stored (DIFFERENCES), kept in a file rewritten only when it changes: switching
# DIFFERENCES rebuilds the meshes.
$(shell mkdir -p $(OUT) && { [ "$$(cat $(OUT)/storage 2>/dev/null)" = "differences=$(DIFFERENCES)" ] || echo "differences=$(DIFFERENCES)" >$(OUT)/storage; })
# Likewise the swept-cell treatment of the operators (SWEPT): switching it rebuilds them.
$(shell mkdir -p $(OUT) && { [ "$$(cat $(OUT)/swept 2>/dev/null)" = "swept=$(SWEPT)" ] || echo "swept=$(SWEPT)" >$(OUT)/swept; })
endif
ifeq ($(filter conservative paper,$(SWEPT)),)
$(error SWEPT=$(SWEPT): expected conservative or paper)
endif
remap_options = $(if $(filter paper,$(SWEPT)),--paper-swept-cells)

MESH_FILES     := $(PLAN_MESHES:%=$(OUT)/meshes/%.cwm)
OPERATOR_FILES := $(PLAN_OPERATORS:%=$(OUT)/operators/%.cwo)
BASE_FILE      := $(OUT)/meshes/$(PLAN_BASE).cwm

plan: $(OUT)/steps.mk
meshes: $(MESH_FILES)
operators: $(OPERATOR_FILES)

# 2. The meshes. With DIFFERENCES=yes every mesh but the base is stored as its difference from
# the base, and so depends on it.
# The base is then built alone (every other product waits for it), so it gets all the cores.
ifeq ($(DIFFERENCES),yes)
$(filter-out $(BASE_FILE),$(MESH_FILES)): $(BASE_FILE)
base_option = $(if $(filter $(PLAN_BASE),$*),,--base $(BASE_FILE))
mesh_threads = $(if $(filter $(PLAN_BASE),$*),$(or $(THREADS),$(CORES)),$(threads))
else
mesh_threads = $(threads)
endif

$(MESH_FILES): $(OUT)/meshes/%.cwm: $(CASE) $(MESHER) $(PLAN_INPUTS) $(OUT)/storage
	@mkdir -p $(OUT)/meshes $(OUT)/logs
	@$(MESHER) --threads $(mesh_threads) $(CASE) --step $(PLAN_MESH_STEP.$*) -o $@ $(base_option) \
	    >$(OUT)/logs/$*.log 2>&1 || { tail -n 5 $(OUT)/logs/$*.log >&2; exit 1; }
	@echo "[$$(ls $(OUT)/meshes | grep -c '^step_.*\.cwm$$')/$(PLAN_UNIQUE_MESHES)] meshes: $@ (step $(PLAN_MESH_STEP.$*), serves $(PLAN_MESH_USES.$*) of $(PLAN_STEPS) steps; $(mesh_threads) threads)"

# 3. The operators, each between the two meshes it maps.
$(OPERATOR_FILES): $(OUT)/operators/%.cwo: $$(OUT)/meshes/$$(PLAN_OPERATOR_FROM.$$*).cwm \
                                           $$(OUT)/meshes/$$(PLAN_OPERATOR_TO.$$*).cwm $(REMAP) \
                                           $(OUT)/swept
	@mkdir -p $(OUT)/operators $(OUT)/logs
	@$(REMAP) --threads $(threads) $(remap_options) $(word 1,$^) $(word 2,$^) -o $@ >$(OUT)/logs/$*.log 2>&1 || { \
	    s=$$?; tail -n 5 $(OUT)/logs/$*.log >&2; \
	    [ $$s -ne 3 ] || echo "$(REMAP) is not built yet: 'make meshes' builds the meshes alone" >&2; \
	    exit $$s; }
	@echo "[$$(ls $(OUT)/operators | grep -c '\.cwo$$')/$(PLAN_OPERATOR_COUNT)] operators: $@"

# 4. The summary: written whole (temporary + rename), printed when made; `make summary`
# prints it again.
$(OUT)/summary.txt: $(OUT)/steps.mk $(MESH_FILES) $(OPERATOR_FILES) $(SUMMARY_SCRIPT) $(OUT)/swept
	@sh $(SUMMARY_SCRIPT) $(OUT) $(PLAN_STEPS) $(PLAN_PAIRS) $(PLAN_UNIQUE_MESHES) \
	    $(PLAN_OPERATOR_COUNT) $(if $(filter yes,$(DIFFERENCES)),$(PLAN_BASE)) >$(OUT)/.summary.txt.tmp && mv $(OUT)/.summary.txt.tmp $@
	$(if $(filter summary,$(MAKECMDGOALS)),,@cat $@)

summary: $(OUT)/summary.txt
	@cat $<

# 5. The solve. It streams the meshes and operators the plan names (all prerequisites of the
# summary), so it depends on the summary; out/solve.txt is written last, once the run ended.
solve: $(OUT)/solve.txt

$(OUT)/solve.txt: $(OUT)/summary.txt $(CASE) $(SOLVER) $(SOLVE_SUMMARY_SCRIPT)
	@mkdir -p $(OUT)/solve $(OUT)/logs
	@r=$(OUT)/solve/restart.cwr; resume=""; \
	if [ -f $$r ] && [ $$r -nt $(CASE) ] && [ $$r -nt $(SOLVER) ] && [ $$r -nt $(OUT)/summary.txt ]; then \
	    resume="--restart $$r"; echo "solve: resuming from $$r"; \
	else rm -rf $(OUT)/solve && mkdir -p $(OUT)/solve; fi; \
	echo "solve: $(SOLVER) $(CASE) --plan $(OUT)/steps.mk ($(or $(THREADS),$(CORES)) threads; log: $(OUT)/logs/solve.log)"; \
	$(SOLVER) --threads $(or $(THREADS),$(CORES)) $(CASE) --plan $(OUT)/steps.mk -o $(OUT)/solve $$resume \
	    >$(OUT)/logs/solve.log 2>&1 || { s=$$?; tail -n 5 $(OUT)/logs/solve.log >&2; exit $$s; }
	@sh $(SOLVE_SUMMARY_SCRIPT) $(OUT) >$(OUT)/.solve.txt.tmp && mv $(OUT)/.solve.txt.tmp $@
	@cat $@

# 6. The sequential statics. Each static step's mesh is the plan's mesh of that step (step n
# mod PLAN_STEPS of a periodic plan); its solve writes a temporary folder, renamed when done.
STATIC_EVERY ?= 1
ifeq ($(origin STATIC_STEPS),undefined)
STATIC_STEPS := $(if $(filter-out 0,$(PLAN_PERIOD_STEPS)),$(shell seq 0 $(STATIC_EVERY) $$(( $(PLAN_PERIOD_STEPS) - 1 ))))
endif
# "NNNN:STEM" per static step (STEM "beyond" past the end of a plan that is not periodic).
static_pairs := $(shell echo "$(PLAN_STEP_MESH)" | awk -v steps="$(STATIC_STEPS)" -v periodic="$(PLAN_PERIODIC)" '{ \
    n = split(steps, s, " "); for (i = 1; i <= n; i++) { \
      p = s[i] < NF ? s[i] : periodic == "yes" ? s[i] % NF : -1; \
      printf "%04d:%s ", s[i], p < 0 ? "beyond" : $$(p + 1) } }')
ifneq ($(filter %:beyond,$(static_pairs)),)
$(error static steps $(patsubst %:beyond,%,$(filter %:beyond,$(static_pairs))) are beyond the plan's $(PLAN_STEPS) steps)
endif
$(foreach p,$(static_pairs),$(eval STATIC_MESH.$(word 1,$(subst :, ,$(p))) := $(word 2,$(subst :, ,$(p)))))
STATIC_DIRS := $(foreach p,$(static_pairs),$(OUT)/static/step_$(word 1,$(subst :, ,$(p))))
STATIC_FILES := $(STATIC_DIRS:%=%/forces.csv)

statics: $(OUT)/statics.csv

# The list of static steps, rewritten only when it changes, so that statics.csv is rebuilt
# when the list shrinks too (a coarser STATIC_EVERY): it then leaves the former steps' folders
# out of the table (they stay on disk).
$(OUT)/static/steps.txt: FORCE
	@mkdir -p $(OUT)/static
	@echo "$(STATIC_STEPS)" | cmp -s - $@ || echo "$(STATIC_STEPS)" >$@
FORCE:

$(STATIC_FILES): $(OUT)/static/step_%/forces.csv: $$(OUT)/meshes/$$(STATIC_MESH.$$*).cwm $(CASE) $(SOLVER)
	@mkdir -p $(OUT)/static $(OUT)/logs
	@rm -rf $(OUT)/static/.step_$*.tmp
	@$(SOLVER) --threads $(threads) $(CASE) --plan $(OUT)/steps.mk --static-step $$(expr $* + 0) \
	    --vtk surface -o $(OUT)/static/.step_$*.tmp >$(OUT)/logs/static_$*.log 2>&1 || { \
	    s=$$?; tail -n 5 $(OUT)/logs/static_$*.log >&2; exit $$s; }
	@rm -rf $(OUT)/static/step_$* && mv $(OUT)/static/.step_$*.tmp $(OUT)/static/step_$*
	@echo "[$$(for f in $(STATIC_FILES); do [ -f $$f ] && echo; done | wc -l)/$(words $(STATIC_FILES))] statics: step $* ($$(sed -n 's/.*static step [0-9]*: \(phi [^,]*, delta [^,]*\),.*/\1/p' $(OUT)/logs/static_$*.log); $$(sed -n 's/.*steady: \([0-9]* cycles, residual down [0-9.]* orders\).*/\1/p' $(OUT)/logs/static_$*.log))"

$(OUT)/statics.csv: $(STATIC_FILES) $(OUT)/static/steps.txt $(STATICS_SCRIPT)
	@[ -n "$(STATIC_FILES)" ] || { echo "statics: no static step (the motion has no period in whole steps: give STATIC_STEPS)" >&2; exit 1; }
	@sh $(STATICS_SCRIPT) $(STATIC_DIRS) >$(OUT)/.statics.csv.tmp && mv $(OUT)/.statics.csv.tmp $@
	@echo "statics: $@ ($(words $(STATIC_FILES)) steps)"

$(MESHER) $(REMAP) $(SOLVER):
	@echo "$@ is missing: build first (./setup.sh or cmake --build build)" >&2; exit 1

clean:
	rm -rf $(OUT)
