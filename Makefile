# Makefile - builds, tests and installs gait (GNU make).
#
#   make                  libgait.a, libgait.so and every example, in build/
#   make test             unit tests, archive check, example smoke runs
#   make check            -Werror rebuild, ASan+UBSan, header as C++, valgrind,
#                         the fuzz targets briefly (check-fuzz),
#                         results-check (docs/ and the README table current),
#                         robustness-check (docs/robustness.md current),
#                         same bits across compilers and platforms, installs
#   make run              the main job: the shipped walking gait's summary
#   make bench            speed, accuracy and memory figures
#   make stack-sizes      stack needed per compiler and optimisation level
#   make results          regenerate docs/results.md, its figures, experiments.md
#   make stability        docs/stability.tsv (make check-stability: presets walk 120 s)
#   make model-study      docs/model_study.md and its figures from the study's runs
#                         (make model-study-check: the committed ones are current)
#   make ensemble         docs/ensemble.md from the independent searches of docs/runs/ensemble/
#                         (make ensemble-check: the committed page is current)
#   make basins           the generated tables of docs/basins.md (issue 30; make basins-check)
#   make devices          docs/devices.md from the device protocol's runs of docs/runs/devices/
#                         (make devices-check: the committed page is current)
#   make robustness       docs/robustness.md: steps, rough ground, strength, pushes per gait,
#                         measuring only the gaits whose cache key changed (docs/runs/robustness/;
#                         make robustness-check, in make check: the page is current, no simulation)
#   make web              the page build/web/gait.html (docs/web.md); make check-web
#   make fuzz             libFuzzer targets (docs/hardening.md); make check-fuzz
#                         (in make check): each for 10 s, skipped without libFuzzer
#   make install          PREFIX=/usr/local, DESTDIR honoured (with the man page gait.1)
#   make check-layers     which file of src/ calls which (from nm); fails on a
#                         circle (also part of make test)
#   make check-docs       every command of the sh blocks of README.md, docs/cli.md,
#                         docs/fair_study.md and docs/opensim.md runs; the docs' figures
#                         against the tools, the stack and size figures against a fresh
#                         make stack-sizes
#   make amalgamation     the library as one gait.c beside gait.h
#   make mpi              the optimiser for MPI (where mpicc exists)
#   make help             this list
#   make clean
#
# Strict C99 against libc and libm only. Every artefact goes under $(BUILD).

CC ?= cc
CXX ?= g++
CFLAGS ?= -O3 -g
LDFLAGS ?=
LDLIBS ?=
NM ?= nm
VALGRIND ?= valgrind
PREFIX ?= /usr/local
LIBDIR ?= $(PREFIX)/lib
INCLUDEDIR ?= $(PREFIX)/include
DESTDIR ?=

# Output directory; the variant builds of `make check` nest inside it.
BUILD ?= build

# Always added, after CFLAGS so they cannot be lost: -ffp-contract=off keeps
# results bit-identical across compilers and flags (no fused multiply-add);
# never add -ffast-math. XCFLAGS carries a variant's extra flags (-Werror,
# sanitizers) into compiling and linking alike.
STD_CFLAGS := -std=c99 -pedantic -Wall -Wextra -ffp-contract=off
XCFLAGS ?=
ALL_CFLAGS = $(CFLAGS) $(STD_CFLAGS) $(XCFLAGS)
ALL_CPPFLAGS = -I. $(CPPFLAGS)

VERSION := $(shell sed -n 's/^\#define GAIT_VERSION_STRING "\([^"]*\)".*/\1/p' gait.h)

# Shared-library names (docs/embedding.md): the file libgait.so.X.Y.Z, its
# SONAME and the development link libgait.so. Before 1.0 every minor version
# may change the ABI (the public structs are part of it), so the SONAME
# carries the minor: libgait.so.0.1; from 1.0 on, the major alone.
VERSION_MAJOR := $(word 1,$(subst ., ,$(VERSION)))
VERSION_MINOR := $(word 2,$(subst ., ,$(VERSION)))
SOVERSION ?= $(if $(filter 0,$(VERSION_MAJOR)),0.$(VERSION_MINOR),$(VERSION_MAJOR))
SONAME := libgait.so.$(SOVERSION)
SO_FILE := libgait.so.$(VERSION)
SONAME_LDFLAGS ?= -Wl,-soname,$(SONAME)
# The library's objects export only gait.h's functions (it marks them with
# default visibility); every other symbol stays inside libgait.so.
LIB_CFLAGS := -fvisibility=hidden

# ------------------------------------------------------------------ sources
# Wildcards, so new files in src/, tests/ and examples/ need no edit here.
# Every object depends on every header (and .def table): a change to gait.h
# or src/gait_internal.h rebuilds everything.

SRC := $(sort $(wildcard src/*.c))
HEADERS := gait.h $(wildcard src/*.h src/*.def)
TEST_SRC := tests/run.c $(sort $(wildcard tests/test_*.c))
TEST_HEADERS := $(wildcard tests/*.h tests/*.def tests/fuzz/*.h)
EXAMPLE_NAMES := $(sort $(basename $(notdir $(wildcard examples/*.c))))

OBJ := $(SRC:src/%.c=$(BUILD)/obj/static/%.o)
PIC_OBJ := $(SRC:src/%.c=$(BUILD)/obj/pic/%.o)
TEST_OBJ := $(TEST_SRC:tests/%.c=$(BUILD)/obj/tests/%.o)
LIB_A := $(BUILD)/libgait.a
LIB_SO := $(BUILD)/libgait.so
RUNNER := $(BUILD)/run_tests
EXAMPLES := $(addprefix $(BUILD)/,$(EXAMPLE_NAMES))
BENCH_INTERNAL := $(BUILD)/bench-internal

# Recompile everything when the compiler or its flags change (not only when
# sources do), so `make CFLAGS=...` never mixes objects of two settings.
FLAGS_STAMP := $(BUILD)/.flags
BUILD_ID = $(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(LDFLAGS) $(LDLIBS)

# --------------------------------------------------------- smoke commands
# One shell command per example, run in order by `make test` (stop at the
# first failure). By default build/NAME runs with the argument line of
# examples/NAME.smoke (shell syntax; no file = no arguments); keep each run to
# a few seconds. For more, append: EXAMPLE_SMOKE += $(BUILD)/NAME --other;
# Entries end in ';'. Use $(BUILD), not build/, so variant builds run their
# own binaries. A chain a && b && c must end in || { ...; exit 1; }: set -e
# does not stop at a failure inside an AND list.
# Their /tmp/ paths are put under $(SMOKE_TMP), a private temporary
# directory of the build (also TMPDIR for the smoke commands), so make test
# writes no fixed names into the system's temporary directory.
SMOKE_TMP = $(BUILD)/tmp
smoke_args = $(if $(wildcard examples/$(1).smoke), $(subst /tmp/,$(SMOKE_TMP)/,$(shell cat examples/$(1).smoke)))
EXAMPLE_SMOKE = $(foreach e,$(EXAMPLE_NAMES),$(BUILD)/$(e)$(call smoke_args,$(e));)

# Test suites (tests/suites.h names; run.c matches by substring) that
# `make check` runs under valgrind memcheck.
VALGRIND_SUITES ?= api dynamics contact integrator muscle reflex spec cmaes
VALGRIND_FLAGS ?= -q --error-exitcode=1 --leak-check=full

# Variant builds of `make check`.
ASAN_CFLAGS ?= -g -O1
# float-cast-overflow (a double converted to an integer type it does not
# fit) is part of clang's -fsanitize=undefined but not of gcc's, so it is
# named; -fno-sanitize-recover=all makes every report stop the run (exit 1).
SANITIZE ?= -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
# 0 skips tests/check_archive.sh (sanitizers add their own symbols).
ARCHIVE_CHECK ?= 1

.SUFFIXES:
.DELETE_ON_ERROR:
.PHONY: all lib examples test check check-werror check-asan check-cxx check-stability stability \
        check-valgrind check-bits run bench reproduce reproduce-beyond results results-check model-study model-study-check ensemble ensemble-check basins basins-check devices devices-check robustness robustness-check install \
        uninstall check-install stack-sizes clean FORCE help check-docs check-layers

all: lib examples
lib: $(LIB_A) $(LIB_SO)
examples: $(EXAMPLES) $(BENCH_INTERNAL)

# ---------------------------------------------------------------- library

$(FLAGS_STAMP): FORCE
	@mkdir -p $(@D)
	@if [ "$$(cat $@ 2>/dev/null)" != '$(BUILD_ID)' ]; then \
	    echo '$(BUILD_ID)' > $@; fi

$(BUILD)/obj/static/%.o: src/%.c $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(LIB_CFLAGS) -c -o $@ $<

$(BUILD)/obj/pic/%.o: src/%.c $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(LIB_CFLAGS) -fPIC -c -o $@ $<

$(LIB_A): $(OBJ)
	@mkdir -p $(@D)
	rm -f $@
	$(AR) rcs $@ $(OBJ)

# The file with its version, then the SONAME and libgait.so as symlinks, as
# `make install` lays them out (so build/ programs find the SONAME too).
$(LIB_SO): $(PIC_OBJ)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -shared $(SONAME_LDFLAGS) $(LDFLAGS) -o $(BUILD)/$(SO_FILE) \
	    $(PIC_OBJ) $(LDLIBS) -lm
	ln -sf $(SO_FILE) $(BUILD)/$(SONAME)
	ln -sf $(SONAME) $@

# --------------------------------------------------------------- examples
# Each examples/NAME.c is one program, build/NAME, linked statically.

$(EXAMPLES): $(BUILD)/%: examples/%.c $(LIB_A) $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -pthread $(LDFLAGS) -o $@ $< $(LINKED_OBJ) \
	    $(LIB_A) $(LDLIBS) -lm

# build/gait links the optimiser and the gait-cycle report in (gait optimize,
# gait report, gait sweep --reoptimise run them in a child process, no exec):
# examples/optimize.c and walk.c built with -DGAIT_LINKED, without their main.
LINKED_OBJ_ALL := $(BUILD)/obj/linked/optimize.o $(BUILD)/obj/linked/walk.o
$(BUILD)/gait: LINKED_OBJ = $(LINKED_OBJ_ALL)
$(BUILD)/gait: $(LINKED_OBJ_ALL)
$(BUILD)/obj/linked/%.o: examples/%.c $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DGAIT_LINKED -pthread -c -o $@ $<

# bench's sections 4 and 5 time the library's internal pieces
# (src/gait_internal.h), which only src/ and tests/ include: tests/bench_internal.c
$(BENCH_INTERNAL): tests/bench_internal.c $(LIB_A) $(HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(LDFLAGS) -o $@ $< $(LIB_A) $(LDLIBS) -lm

# ------------------------------------------------------------------ tests

$(BUILD)/obj/tests/%.o: tests/%.c $(HEADERS) $(TEST_HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -pthread -c -o $@ $<

$(RUNNER): $(TEST_OBJ) $(LIB_A)
	$(CC) $(ALL_CFLAGS) -pthread $(LDFLAGS) -o $@ $(TEST_OBJ) $(LIB_A) \
	    $(LDLIBS) -lm

test: $(RUNNER) $(LIB_A) $(EXAMPLES) $(BENCH_INTERNAL)
ifeq ($(ARCHIVE_CHECK),1)
test: $(LIB_SO)
endif
	$(RUNNER)
ifeq ($(ARCHIVE_CHECK),1)
	NM='$(NM)' sh tests/check_archive.sh $(LIB_A)
	NM='$(NM)' CC='$(CC)' sh tests/check_exports.sh $(LIB_SO) $(SONAME)
	NM='$(NM)' sh tests/check_layers.sh $(LIB_A)
endif
	sh tests/check_internal_header.sh
	@mkdir -p $(SMOKE_TMP)
	@export TMPDIR='$(abspath $(SMOKE_TMP))'; set -ex; $(EXAMPLE_SMOKE) :

# ----------------------------------------------------------------- checks
# Run in sequence; each step is also a target of its own.

check:
	$(MAKE) check-docs
	$(MAKE) check-werror
	$(MAKE) check-asan
	$(MAKE) check-cxx
	$(MAKE) check-valgrind
	$(MAKE) check-bits
	$(MAKE) check-web
	$(MAKE) check-fuzz
	$(MAKE) results-check
	$(MAKE) model-study-check
	$(MAKE) ensemble-check
	$(MAKE) basins-check
	$(MAKE) devices-check
	$(MAKE) robustness-check
	$(MAKE) check-stability

# Every command line of the ```sh blocks of README.md, docs/cli.md,
# docs/fair_study.md and docs/opensim.md, run in
# a temporary directory with build/gait, build/optimize and build/walk on
# PATH as gait, gait-optimize and gait-walk (tests/check_doc_commands.sh;
# make lines, installs and chromium/mpirun lines skipped with the reason);
# then the figures the docs quote against the tools (tests/check_doc_figures.sh);
# then the stack and size figures (docs/generated/stack.tsv, and the marked
# figures of gait.h, README.md and docs/ filled in from it): every compiler and
# level of make stack-sizes measured again (builds in $(BUILD)/stack-sizes/,
# minutes the first time), each configuration of the record with the same
# compiler version and libc compared line for line (others skipped with the
# reason), and the marked figures compared with the record (tests/gen_figures.sh).
check-docs: $(BUILD)/gait $(BUILD)/optimize $(BUILD)/walk $(BUILD)/amalgamation/gait.c \
            $(BUILD)/amalgamation/gait.h
	sh tests/check_doc_commands.sh $(BUILD) README.md docs/cli.md docs/fair_study.md docs/opensim.md
	sh tests/check_doc_figures.sh $(BUILD)
	STACK_CCS='$(STACK_CCS)' STACK_OPTS='$(STACK_OPTS)' MAKE='$(MAKE)' \
	    sh tests/stack_measure.sh $(BUILD) $(BUILD)/stack-sizes-check.tsv
	sh tests/gen_figures.sh check $(BUILD)/stack-sizes-check.tsv

# The files of src/ call each other in layers, with no circle: the calls
# between them from nm on the archive, then the layers (docs/embedding.md,
# "The files of src/"); fails naming the files of a circle. Only src/ and
# tests/ include src/gait_internal.h (tests/check_internal_header.sh).
check-layers: $(LIB_A)
	NM='$(NM)' sh tests/check_layers.sh $(LIB_A)
	sh tests/check_internal_header.sh

# The targets, from the list at the top of this file.
help:
	@sed -n '/^#   make/,/^$$/s/^#   /  /p' Makefile

# Every preset walks 120 s under DOPRI5 at rtol 1e-5 and 1e-7 and RKC at 1e-4
# (docs/stability.md); a few minutes.
check-stability: $(BUILD)/gait
	sh tests/stability_table.sh $(BUILD)/gait --check

# docs/stability.tsv: every preset's stability figures (gait stability --tsv),
# read by `make results` for the stability table of docs/results.md.
stability: $(BUILD)/gait
	sh tests/stability_table.sh $(BUILD)/gait docs/stability.tsv

check-werror:
	$(MAKE) BUILD=$(BUILD)/werror XCFLAGS=-Werror all test

check-asan:
	ASAN_OPTIONS=detect_leaks=1 \
	UBSAN_OPTIONS=print_stacktrace=1 \
	$(MAKE) BUILD=$(BUILD)/asan CFLAGS='$(ASAN_CFLAGS)' \
	    XCFLAGS='$(SANITIZE)' ARCHIVE_CHECK=0 test

# gait.h must also be valid C++ (the extern "C" guard, no C-only syntax).
check-cxx:
	@mkdir -p $(BUILD)/cxx
	printf '#include "gait.h"\nint main() { return gait_version_number() == GAIT_VERSION_NUMBER ? 0 : 1; }\n' \
	    > $(BUILD)/cxx/header.cc
	$(CXX) -x c++ -fsyntax-only -Wall -Wextra -pedantic -Werror -I. \
	    $(BUILD)/cxx/header.cc

check-valgrind: $(RUNNER)
	@if command -v $(VALGRIND) >/dev/null 2>&1; then \
	    set -ex; for s in $(VALGRIND_SUITES); do \
	        $(VALGRIND) $(VALGRIND_FLAGS) $(RUNNER) $$s; done; \
	else echo "check-valgrind: $(VALGRIND) not installed, skipped"; fi

# Same bits everywhere (docs/determinism.md): the sources built as a host
# would, with gcc, clang, -march=native, -m32 SSE2, and AArch64 under
# qemu-user, must give tests/golden.h to the bit; missing tools are skipped.
check-bits:
	sh tests/check_bits.sh $(BUILD)

# ------------------------------------------------------- further targets
# The main job: evaluate the shipped walking gait, print its summary, write
# the mean gait cycle (CSV) and its figure against experimental data (SVG).
run: $(BUILD)/walk
	$(BUILD)/walk --csv $(BUILD)/gait_cycle.csv --svg $(BUILD)/gait_cycle.svg

# Speed, accuracy and memory figures (docs/performance.md); about 3 minutes.
bench: $(BUILD)/bench $(BENCH_INTERNAL) $(BUILD)/optimize
	$(BUILD)/bench
	$(BENCH_INTERNAL)
	sh examples/bench_search.sh $(BUILD)

# Stack needed per compiler and optimisation level (docs/embedding.md, the
# GAIT_*_STACK_SIZE of gait.h): the library and examples/stack.c built with
# each in $(BUILD)/stack-sizes/, then run (tests/stack_measure.sh); the
# figures become docs/generated/stack.tsv and fill the marked figures of
# gait.h, README.md and docs/ (tests/gen_figures.sh; make check-docs measures
# again and compares). Minutes; missing compilers skipped (their rows kept).
STACK_CCS ?= gcc clang
STACK_OPTS ?= -O0 -O2 -O3
stack-sizes:
	STACK_CCS='$(STACK_CCS)' STACK_OPTS='$(STACK_OPTS)' MAKE='$(MAKE)' \
	    sh tests/stack_measure.sh $(BUILD) $(BUILD)/stack-sizes.tsv
	sh tests/gen_figures.sh update $(BUILD)/stack-sizes.tsv
	@sed -n '/<!--gen:stack.table-->/,/<!--\/gen-->/p' docs/embedding.md | sed '1d;$$d'

# The paper's experiment chains, loads and inclines, re-optimised from the
# level gait (docs/experiments.md): both chains at once, one core each,
# resumable (run it again after an interrupt), results in $(BUILD)/reproduce.
# Hours of CPU; REPRODUCE_FLAGS passes settings (e.g. GENS=100 PATIENCE=30).
reproduce: $(BUILD)/optimize
	OPTIMIZE=$(BUILD)/optimize OUT=$(BUILD)/reproduce $(REPRODUCE_FLAGS) sh examples/reproduce.sh all

# Beyond the paper: downhill (-5, -10 deg) and the level gait at Bovi 2011's
# other speeds (1.2, 0.85, 1.96 m/s); results in $(BUILD)/reproduce too.
reproduce-beyond: $(BUILD)/optimize
	OPTIMIZE=$(BUILD)/optimize OUT=$(BUILD)/reproduce $(REPRODUCE_FLAGS) sh examples/reproduce.sh beyond

# ----------------------------------------------------------------- results
# docs/results.md, its SVG figures, results.csv and docs/experiments.md from
# the shipped presets (examples/results.c, docs/experiments.md; well under a
# minute). Uses docs/experiments.txt (the record of the optimisation chains)
# and docs/results_notes.md (hand-written interpretation) if they exist.
# RESULTS_ARGS adds conditions, e.g. RESULTS_ARGS='try:5:0:best.txt'.
# decline5: downhill (beyond the paper; incline20 is a preset now); the
# self-selected-speed sweeps of docs/deficits.md (level, weak80, contract60 at
# the targets 1.25 and 1.0 m/s)
SWEEP = $(foreach c,level weak80 contract60,$(foreach v,1.25 1.0,\
    $(c)_v$(v):0:0:docs/runs/deficits/$(c)_v$(v).verified.txt:$(if $(filter level,$(c)),docs/models/v1.txt,docs/models/v1/$(c).txt):$(v)))
# (the gaits of decline5 and of the sweeps were found under model version 1: each carries its file;
# level_v1, version 1's level gait, is the level of the chains' trends until they are found again)
# the spread of every figure over each condition's independent searches (issue 29):
# the ensemble runner's runs; level's are the recipe level_v2_cont, level_v1's level_v1_cont
RESULTS_ENSEMBLE = --ensemble docs/runs/ensemble --recipe level=level_v2_cont \
    --recipe level_v1=level_v1_cont --recipe incline5=incline5_v1s --recipe incline10=incline10_v1s \
    --recipe incline15=incline15_v1s --recipe incline20=incline20_v1s \
    $(foreach d,weak40 weak60 weak80 contract20 contract40 contract60,--recipe $(d)=$(d)_v1s) \
    --recipe level_robust=level_v2_robust --recipe level_tracked=level_v2_track
# version 1's incline gaits (the presets before issue 29 found them again under
# version 2), kept as conditions for the history results_notes.md tells
INCLINES_V1 = $(foreach d,5 10 15 20,incline$(d)_v1:$(d):0:docs/runs/v1/incline$(d).txt:docs/models/v1.txt)
# and version 1's deficit gaits, with their version-1 models, likewise (and the
# sweeps' 1.5 m/s points)
DEFICITS_V1 = $(foreach d,weak40 weak60 weak80 contract20 contract40 contract60,$(d)_v1:0:0:docs/runs/v1/$(d).txt:docs/models/v1/$(d).txt)
RESULTS_ARGS ?= level_v1:0:0:docs/runs/v1/level.txt:docs/models/v1.txt $(INCLINES_V1) $(DEFICITS_V1) decline5:-5:0:docs/runs/decline5.txt:docs/models/v1.txt $(SWEEP)
# the ankle exoskeleton example (examples/exo.c) with its re-optimised gait;
# exit 1 = a run fell (the shipped gait with the assist does), reported in the file
# (found under model version 1: run with that model and its default, the same figures)
EXO_RUN = $(BUILD)/exo --model docs/models/v1.txt --base docs/runs/v1/level.txt \
    --params docs/runs/exo/exo_2230.verified.txt
results: $(BUILD)/results $(BUILD)/exo
	$(EXO_RUN) > docs/exo_results.txt || [ $$? -eq 1 ]
	$(BUILD)/results --out docs --exo docs/exo_results.txt \
	    $(if $(wildcard docs/experiments.txt),--runs docs/experiments.txt) \
	    $(if $(wildcard docs/results_notes.md),--notes docs/results_notes.md) \
	    $(if $(wildcard docs/stability.tsv),--stability docs/stability.tsv) \
	    $(RESULTS_ENSEMBLE) $(RESULTS_ARGS)
	sh tests/check_results.sh $(if $(wildcard docs/results_notes.md),--notes docs/results_notes.md) \
	    docs $(BUILD)/results $(RESULTS_ARGS)
	sh tests/check_readme_table.sh docs/results_readme.md README.md

# docs/model_study.md and docs/model_study/*.svg (issue 23) from the gaits of
# docs/runs/model_study/gaits.tsv: each evaluated with its model, its
# stability measured (a few minutes; examples/model_study.sh)
model-study: $(BUILD)/walk $(BUILD)/swing $(BUILD)/gait $(BUILD)/results
	sh examples/model_study.sh $(BUILD) docs/model_study.md

# docs/model_study.md and its figures regenerated (without the stability
# measures, which take minutes) under $(BUILD) and compared with the committed
# ones: every table but the stability table, every figure.
model-study-check: $(BUILD)/walk $(BUILD)/swing $(BUILD)/gait $(BUILD)/results
	sh examples/model_study.sh $(BUILD) $(BUILD)/model-study-check/model_study.md --quick
	sh tests/check_model_study.sh docs/model_study.md $(BUILD)/model-study-check/model_study.md

# docs/ensemble.md (issue 29) from the independent searches of
# docs/runs/ensemble/ (examples/ensemble.sh runs them; examples/ensemble_table.sh
# tabulates them: each verified best evaluated again by build/walk; seconds).
ensemble: $(BUILD)/walk
	sh examples/ensemble_table.sh $(BUILD) docs/runs/ensemble docs/ensemble.md

# docs/ensemble.md regenerated under $(BUILD) and compared with the committed one.
ensemble-check: $(BUILD)/walk
	@mkdir -p $(BUILD)/ensemble-check
	sh examples/ensemble_table.sh $(BUILD) docs/runs/ensemble $(BUILD)/ensemble-check/ensemble.md
	cmp $(BUILD)/ensemble-check/ensemble.md docs/ensemble.md
	@echo "ensemble-check: docs/ensemble.md is up to date"

# The generated tables of docs/basins.md (issue 30) from the committed runs
# (examples/basins_page.sh; seconds); basins-check compares without writing.
basins: $(BUILD)/walk $(BUILD)/gait
	sh examples/basins_page.sh $(BUILD)

basins-check: $(BUILD)/walk $(BUILD)/gait
	sh examples/basins_page.sh $(BUILD) --check

# docs/devices.md (issue 31) from the device protocol's searches of
# docs/runs/devices/ (docs/runs/devices/run_devices.sh runs them;
# examples/devices_table.sh tabulates them: each verified best evaluated again
# by build/gait eval --json with its model, and walked 120 s with the devices
# switched off at 5 s; a condition without runs says "not run yet").
devices: $(BUILD)/gait
	sh examples/devices_table.sh $(BUILD) docs/runs/devices docs/devices.md

# docs/devices.md regenerated under $(BUILD) and compared with the committed one.
devices-check: $(BUILD)/gait
	@mkdir -p $(BUILD)/devices-check
	sh examples/devices_table.sh $(BUILD) docs/runs/devices $(BUILD)/devices-check/devices.md
	cmp $(BUILD)/devices-check/devices.md docs/devices.md
	@echo "devices-check: docs/devices.md is up to date"

# docs/robustness.md (issue 32): gait robustness for every preset and the
# gaits of ROBUSTNESS_GAITS ([NAME=]FILE[:MODEL]), with the metabolic power on
# rough ground against the flat (examples/robustness_table.sh). Each gait's
# runs are cached in docs/runs/robustness/NAME.json under a key of its vector,
# model, environment and the options: only a gait whose key changed is measured
# again (1-2 min of CPU each, two at a time). ROBUSTNESS_FLAGS=--force measures all.
# level_v1.0: the level gait re-optimised for 1.0 m/s (model version 1), Voloshina's speed
ROBUSTNESS_GAITS ?= level_v1.0=docs/runs/deficits/level_v1.0.verified.txt:docs/models/v1.txt
ROBUSTNESS_TABLE = sh examples/robustness_table.sh --voloshina level_v1.0
robustness: $(BUILD)/gait
	$(ROBUSTNESS_TABLE) $(ROBUSTNESS_FLAGS) $(BUILD) docs/runs/robustness docs/robustness.md $(ROBUSTNESS_GAITS)

# docs/robustness.md again from the cache alone (no simulation: every gait's
# entry must have its current key) under $(BUILD), compared with the committed one.
robustness-check: $(BUILD)/gait
	@mkdir -p $(BUILD)/robustness-check
	$(ROBUSTNESS_TABLE) --cached $(BUILD) docs/runs/robustness $(BUILD)/robustness-check/robustness.md \
	    $(ROBUSTNESS_GAITS)
	cmp $(BUILD)/robustness-check/robustness.md docs/robustness.md
	@echo "robustness-check: docs/robustness.md is up to date"

# Fails if docs/ is not what `make results` would write now (a stale page).
results-check: $(BUILD)/results $(BUILD)/exo
	$(EXO_RUN) > $(BUILD)/exo_results.txt || [ $$? -eq 1 ]
	cmp $(BUILD)/exo_results.txt docs/exo_results.txt
	$(BUILD)/results --quiet --out $(BUILD)/results-check --exo docs/exo_results.txt \
	    $(if $(wildcard docs/experiments.txt),--runs docs/experiments.txt) \
	    $(if $(wildcard docs/results_notes.md),--notes docs/results_notes.md) \
	    $(if $(wildcard docs/stability.tsv),--stability docs/stability.tsv) \
	    $(RESULTS_ENSEMBLE) $(RESULTS_ARGS)
	for f in $(BUILD)/results-check/*; do cmp "$$f" "docs/$${f##*/}" || exit 1; done
	sh tests/check_readme_table.sh docs/results_readme.md README.md
	@echo "results-check: docs/ and the README's preset table are up to date"

$(BUILD)/walk: examples/gaitcycle.h examples/svgplot.h examples/data/bovi2011_medium.h examples/data/bovi2011_speeds.h examples/data/emg_onoff.h
$(BUILD)/results: examples/gaitcycle.h examples/svgplot.h examples/results_experiments.h \
    examples/data/dorn2015_reported.h examples/data/bovi2011_medium.h examples/data/emg_onoff.h

# make test: a short run of every preset plus one falling condition, written
# under $(BUILD) (never docs/), then the consistency check and its self-test,
# and the level row against build/walk's summary of the same run; the
# committed page (docs/, read only) against the same checks and its notes;
# --notes and --stability on hand-made inputs; docs/validation.md against
# build/walk's output now.
# (level_v1: the level of the chains' model, version 1, that the trends are drawn against)
RESULTS_SMOKE_ARGS = fall5:5:0: level_v1:0:0:docs/runs/v1/level.txt:docs/models/v1.txt
EXAMPLE_SMOKE += $(BENCH_INTERNAL) --quick >/dev/null;
EXAMPLE_SMOKE += sh tests/check_spread.sh $(BUILD);
EXAMPLE_SMOKE += $(BUILD)/results --quiet --out $(BUILD)/results-smoke --duration 4 \
    $(RESULTS_SMOKE_ARGS) && $(BUILD)/walk --duration 4 --csv $(BUILD)/results-smoke-walk.csv \
    --svg $(BUILD)/results-smoke-walk.svg > $(BUILD)/results-smoke-walk.txt && \
    sh tests/check_results.sh --self-test --walk $(BUILD)/results-smoke-walk.txt \
    $(BUILD)/results-smoke $(BUILD)/results $(RESULTS_SMOKE_ARGS) && \
    sh tests/check_results.sh --notes docs/results_notes.md docs $(BUILD)/results $(RESULTS_ARGS) && \
    sh tests/check_results_options.sh $(BUILD)/results $(BUILD)/results-options && \
    sh tests/check_validation.sh $(BUILD)/walk docs/validation.md $(BUILD)/validation-check || \
    { echo 'make test: the results checks failed' >&2; exit 1; };

# libFuzzer targets: make fuzz, make fuzz-build (docs/hardening.md).
include tests/fuzz/fuzz.mk

# The browser page: make web, make check-web (examples/web/web.mk, docs/web.md).
include examples/web/web.mk

# ---------------------------------------------------------------- install

# libgait.so.X.Y.Z with the links libgait.so.SOVERSION (the SONAME, found by
# the loader) and libgait.so (found by -lgait). Run ldconfig after installing
# into a system directory; docs/embedding.md has the run path and --static.
install: $(LIB_A) $(LIB_SO)
	install -d $(DESTDIR)$(INCLUDEDIR) $(DESTDIR)$(LIBDIR)/pkgconfig
	install -m 644 gait.h $(DESTDIR)$(INCLUDEDIR)/gait.h
	install -m 644 $(LIB_A) $(DESTDIR)$(LIBDIR)/libgait.a
	install -m 755 $(BUILD)/$(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SO_FILE)
	ln -sf $(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libgait.so
	sed -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' \
	    -e 's|@INCLUDEDIR@|$(INCLUDEDIR)|g' -e 's|@VERSION@|$(VERSION)|g' \
	    gait.pc.in > $(BUILD)/gait.pc
	install -m 644 $(BUILD)/gait.pc $(DESTDIR)$(LIBDIR)/pkgconfig/gait.pc

uninstall:
	rm -f $(DESTDIR)$(INCLUDEDIR)/gait.h $(DESTDIR)$(LIBDIR)/libgait.a \
	    $(DESTDIR)$(LIBDIR)/$(SO_FILE) $(DESTDIR)$(LIBDIR)/$(SONAME) \
	    $(DESTDIR)$(LIBDIR)/libgait.so $(DESTDIR)$(LIBDIR)/pkgconfig/gait.pc

# A staged install (DESTDIR) and one into a prefix, each checked: the files
# and links, the SONAME, a program built with the installed gait.pc linked
# shared (run path) and static, the installed tools and their helpers, and
# the sources built with gait.h in an include/ directory of its own.
INSTALL_CHECK := $(BUILD)/install-check
check-install: $(LIB_A) $(LIB_SO) $(BUILD)/gait $(BUILD)/optimize $(BUILD)/walk
	rm -rf $(INSTALL_CHECK)
	$(MAKE) --no-print-directory install DESTDIR=$(abspath $(INSTALL_CHECK))/stage PREFIX=/usr
	$(MAKE) --no-print-directory install PREFIX=$(abspath $(INSTALL_CHECK))/prefix
	CC='$(CC)' SONAME='$(SONAME)' SO_FILE='$(SO_FILE)' VERSION='$(VERSION)' \
	    sh tests/check_install.sh $(INSTALL_CHECK)
	$(MAKE) --no-print-directory uninstall DESTDIR=$(abspath $(INSTALL_CHECK))/stage PREFIX=/usr
	@left=$$(find $(INSTALL_CHECK)/stage ! -type d); if [ -n "$$left" ]; then \
	    echo "check-install: FAIL: uninstall left $$left"; exit 1; fi
	@echo "check-install: OK"
check: check-install

clean:
	rm -rf $(BUILD)

FORCE:

# optimize: an IPOP search (one restart, on RKC) interrupted twice, before
# and after its restart, and resumed from its checkpoint ends with the same
# best vector and the same --verify vector (the best under DOPRI5) as the
# uninterrupted search (docs/optimize.md, "Checkpoint and resume"); the same
# search without --verify finds the same best (verifying never steers it).
OPT_SMOKE = $(BUILD)/optimize --gens 2 --pop 4 --threads 1 --duration 0.3 --restarts 1 \
    --env integrator=rkc
EXAMPLE_SMOKE += $(OPT_SMOKE) --out $(BUILD)/smoke_ipop.txt --verify $(BUILD)/smoke_ipop_v.txt >/dev/null && \
    $(OPT_SMOKE) --out $(BUILD)/smoke_ipop_nv.txt >/dev/null && \
    $(OPT_SMOKE) --max-evals 7 --out $(BUILD)/smoke_ipop_r.txt --verify $(BUILD)/smoke_ipop_rv.txt \
        --checkpoint $(BUILD)/smoke_ipop_r.ckpt >/dev/null && \
    $(BUILD)/optimize --resume $(BUILD)/smoke_ipop_r.ckpt --max-evals 17 --threads 2 >/dev/null && \
    $(BUILD)/optimize --resume $(BUILD)/smoke_ipop_r.ckpt --max-evals 0 >/dev/null && \
    cmp $(BUILD)/smoke_ipop.txt $(BUILD)/smoke_ipop_r.txt && \
    cmp $(BUILD)/smoke_ipop.txt $(BUILD)/smoke_ipop_nv.txt && \
    cmp $(BUILD)/smoke_ipop_v.txt $(BUILD)/smoke_ipop_rv.txt && \
    grep -q '^\# gait optimize: verified objective' $(BUILD)/smoke_ipop_v.txt || \
    { echo 'make test: the optimize resume checks failed' >&2; exit 1; };
# the same with --horizon and --verify-horizon (fresh runs of the verifying
# horizon under three integrator settings): the best is the same with and
# without --verify, and a vector is verified
OPT_HSMOKE = $(BUILD)/optimize --gens 2 --pop 4 --threads 1 --duration 0.3 --horizon 0.6 \
    --verify-horizon 0.9 --env integrator=rkc --seed 3
EXAMPLE_SMOKE += $(OPT_HSMOKE) --out $(BUILD)/smoke_hz.txt --verify $(BUILD)/smoke_hz_v.txt \
        > $(BUILD)/smoke_hz.out && \
    $(OPT_HSMOKE) --out $(BUILD)/smoke_hz_nv.txt >/dev/null && \
    cmp $(BUILD)/smoke_hz.txt $(BUILD)/smoke_hz_nv.txt && \
    grep -q 'walked 0.9 of 0.9 s' $(BUILD)/smoke_hz.out && \
    grep -q '^\# gait optimize: verified objective' $(BUILD)/smoke_hz_v.txt || \
    { echo 'make test: the optimize --verify-horizon checks failed' >&2; exit 1; };
# early rejection (docs/optimize.md): candidates are stopped (the search's
# output says so), and the search is the same bits on 1 and 2 threads and
# when interrupted and resumed (its checkpoint's rejection counters too)
OPT_RSMOKE = $(BUILD)/optimize --gens 4 --pop 8 --duration 1 --horizon 2 --sigma-rel 0.005 \
    --env integrator=rkc --seed 7
EXAMPLE_SMOKE += $(OPT_RSMOKE) --threads 1 --out $(BUILD)/smoke_rj1.txt --checkpoint $(BUILD)/smoke_rj1.ckpt \
        > $(BUILD)/smoke_rj1.out && \
    $(OPT_RSMOKE) --threads 2 --out $(BUILD)/smoke_rj2.txt --checkpoint $(BUILD)/smoke_rj2.ckpt >/dev/null && \
    $(OPT_RSMOKE) --threads 1 --max-evals 17 --out $(BUILD)/smoke_rj3.txt \
        --checkpoint $(BUILD)/smoke_rj3.ckpt >/dev/null && \
    $(BUILD)/optimize --resume $(BUILD)/smoke_rj3.ckpt --max-evals 0 --threads 2 >/dev/null && \
    grep -q 'stopped early' $(BUILD)/smoke_rj1.out && \
    cmp $(BUILD)/smoke_rj1.txt $(BUILD)/smoke_rj2.txt && cmp $(BUILD)/smoke_rj1.txt $(BUILD)/smoke_rj3.txt && \
    [ "$$(grep '^reject' $(BUILD)/smoke_rj1.ckpt)" = "$$(grep '^reject' $(BUILD)/smoke_rj2.ckpt)" ] && \
    [ "$$(grep '^reject' $(BUILD)/smoke_rj1.ckpt)" = "$$(grep '^reject' $(BUILD)/smoke_rj3.ckpt)" ] || \
    { echo 'make test: the optimize early-rejection checks failed' >&2; exit 1; };
# co-optimisation (--device-vars, docs/optimize.md): the same search with the
# phase profile's and the clutch-spring's fields in the design vector; early
# rejection still stops candidates, the search is the same bits on 1 and 2
# threads and when interrupted and resumed (vector and model), a device
# acts in the best (its phase peak is not 0), and gait eval of the model
# and vector it writes repeats the best objective to the bit
OPT_CSMOKE = $(BUILD)/optimize --gens 4 --pop 8 --duration 1 --horizon 2 --sigma-rel 0.005 \
    --env integrator=rkc --seed 7 --device-vars phase --device-vars clutch
OPT_CSMOKE_RUN = $(OPT_CSMOKE) --threads 1 --out $(BUILD)/smoke_co1.txt --checkpoint $(BUILD)/smoke_co1.ckpt \
        > $(BUILD)/smoke_co1.out && \
    $(OPT_CSMOKE) --threads 2 --out $(BUILD)/smoke_co2.txt >/dev/null && \
    $(OPT_CSMOKE) --threads 1 --max-evals 17 --out $(BUILD)/smoke_co3.txt \
        --checkpoint $(BUILD)/smoke_co3.ckpt >/dev/null && \
    $(BUILD)/optimize --resume $(BUILD)/smoke_co3.ckpt --max-evals 0 --threads 2 >/dev/null && \
    grep -q 'stopped early' $(BUILD)/smoke_co1.out && \
    cmp $(BUILD)/smoke_co1.txt $(BUILD)/smoke_co2.txt && cmp $(BUILD)/smoke_co1.txt $(BUILD)/smoke_co3.txt && \
    cmp $(BUILD)/smoke_co1.txt.model $(BUILD)/smoke_co2.txt.model && \
    cmp $(BUILD)/smoke_co1.txt.model $(BUILD)/smoke_co3.txt.model && \
    ! grep -q '^exo_phase_peak 0$$' $(BUILD)/smoke_co1.txt.model && \
    [ "$$(sed -n 's/^\# gait optimize: best objective \([^ ]*\) .*/\1/p' $(BUILD)/smoke_co1.txt)" = \
      "$$($(BUILD)/gait eval --model $(BUILD)/smoke_co1.txt.model --params $(BUILD)/smoke_co1.txt \
          --duration 1 --integrator rkc | sed -n 's/^objective  *\([^ ]*\) .*/\1/p')" ] || \
    { echo 'make test: the optimize --co-opt checks failed' >&2; exit 1; };
EXAMPLE_SMOKE += $(OPT_CSMOKE_RUN)
# ------------------------------------------------- the gait tool (issue 9)
# build/gait (examples/gait.c) and its header-only writers (examples/*.h);
# `make install` also installs it, with the optimiser and the gait-cycle
# report it runs as gait-optimize and gait-walk. make test runs the CLI tests,
# and the Python test where python3 exists (not in sanitized builds: an
# ASan libgait.so cannot be loaded into python).
BINDIR ?= $(PREFIX)/bin
MANDIR ?= $(PREFIX)/share/man
# the Python module (examples/python/gait.py, with the installed library's
# path written in): Debian's directory for modules of every python3
PYTHONDIR ?= $(PREFIX)/lib/python3/dist-packages
EXAMPLE_HEADERS := $(wildcard examples/*.h examples/data/*.h)
$(EXAMPLES) $(TEST_OBJ) $(BENCH_INTERNAL) $(LINKED_OBJ_ALL): $(EXAMPLE_HEADERS)
EXAMPLE_SMOKE += sh tests/test_cli.sh $(BUILD);
# --terrain in every tool (docs/terrain.md)
EXAMPLE_SMOKE += sh tests/test_terrain_cli.sh $(BUILD);
# what a study reads off the tools follows the model in use; the budgets;
# the measures of eval --json (issue 34)
EXAMPLE_SMOKE += sh tests/test_study.sh $(BUILD);
# gait compare against gait eval --json by hand, ensembles' spread, gait sweep (issue 34)
EXAMPLE_SMOKE += sh tests/test_compare.sh $(BUILD);
# the OpenSim files read back, the joint moments by inverse dynamics (issue 34)
EXAMPLE_SMOKE += sh tests/test_opensim.sh $(BUILD);
EXAMPLE_SMOKE += sh tests/check_track.sh $(BUILD);
EXAMPLE_SMOKE += sh tests/check_trace.sh $(BUILD);
EXAMPLE_SMOKE += sh tests/check_robust.sh $(BUILD);
# make robustness's page generator on one preset, short: its row against the tools, the cache
EXAMPLE_SMOKE += sh tests/check_robustness_table.sh $(BUILD);
# the device kinds through the tools: fields, refusals, --co-opt's errors,
# a search with a fixed device (issue 31)
EXAMPLE_SMOKE += sh tests/check_devices.sh $(BUILD);
EXAMPLE_SMOKE += sh tests/check_devices_table.sh $(BUILD);
ifeq ($(findstring sanitize,$(XCFLAGS)),)
EXAMPLE_SMOKE += sh tests/test_python.sh $(BUILD);
test: $(LIB_SO)
endif
VALGRIND_SUITES += export
check: check-svg
check-svg: $(BUILD)/gait
	sh tests/check_svg_render.sh $(BUILD)
.PHONY: install-tools uninstall-tools check-svg
install: install-tools
uninstall: uninstall-tools
install-tools: $(BUILD)/gait $(BUILD)/optimize $(BUILD)/walk
	install -d $(DESTDIR)$(BINDIR)
	install -m 755 $(BUILD)/gait $(DESTDIR)$(BINDIR)/gait
	install -m 755 $(BUILD)/optimize $(DESTDIR)$(BINDIR)/gait-optimize
	install -m 755 $(BUILD)/walk $(DESTDIR)$(BINDIR)/gait-walk
	install -d $(DESTDIR)$(MANDIR)/man1
	install -m 644 docs/gait.1 $(DESTDIR)$(MANDIR)/man1/gait.1
	$(if $(HAVE_MPICC),install -m 755 $(MPI_OPT) $(DESTDIR)$(BINDIR)/gait-optimize-mpi)
	install -d $(DESTDIR)$(PYTHONDIR)
	sed 's|^_INSTALLED_LIB = None$$|_INSTALLED_LIB = "$(LIBDIR)/libgait.so"|' examples/python/gait.py \
	    > $(DESTDIR)$(PYTHONDIR)/gait.py
	chmod 644 $(DESTDIR)$(PYTHONDIR)/gait.py
uninstall-tools:
	rm -f $(DESTDIR)$(BINDIR)/gait $(DESTDIR)$(BINDIR)/gait-optimize \
	    $(DESTDIR)$(BINDIR)/gait-walk $(DESTDIR)$(BINDIR)/gait-optimize-mpi \
	    $(DESTDIR)$(MANDIR)/man1/gait.1 $(DESTDIR)$(PYTHONDIR)/gait.py

# ------------------------------------------------ amalgamation (issue 9)
# The library as one gait.c beside gait.h, for copy-in embedding (as SQLite
# ships): src/*.c in order, src/gait_internal.h inlined once and the .def
# tables at each include. check-amalgamation compiles it alone with
# -std=c99 -pedantic -Werror, runs the whole test suite against it, and
# checks that the tool built on it prints the same objectives (17 digits,
# so the same bits) as the normal build.
AMALG := $(BUILD)/amalgamation
.PHONY: amalgamation check-amalgamation
amalgamation: $(AMALG)/gait.c $(AMALG)/gait.h

$(AMALG)/gait.h: gait.h
	@mkdir -p $(@D)
	cp gait.h $@

$(AMALG)/gait.c: $(SRC) $(HEADERS) Makefile
	@mkdir -p $(@D)
	awk 'BEGIN { print "/* gait.c - the gait library " \
	        "(every file of src/ in one; made by make amalgamation). */" } \
	    FNR == 1 { print "/* ---- " FILENAME " ---- */" } \
	    /^#include "(\.\.\/)?gait\.h"/ { print "#include \"gait.h\""; next } \
	    /^#include "gait_internal\.h"/ { if (!seen++) inline("src/gait_internal.h"); next } \
	    /^#include "[A-Za-z_0-9]*\.def"/ { f = $$2; gsub(/"/, "", f); inline("src/" f); next } \
	    { print } \
	    function inline(path,   l) { \
	        while ((getline l < path) > 0) { \
	            if (l ~ /^#include "\.\.\/gait\.h"/) l = "#include \"gait.h\""; print l } \
	        close(path) }' $(SRC) > $@

check-amalgamation: $(AMALG)/gait.c $(AMALG)/gait.h $(TEST_OBJ) $(BUILD)/gait
	$(CC) $(CFLAGS) $(STD_CFLAGS) $(XCFLAGS) -Werror -c -o $(AMALG)/gait.o $(AMALG)/gait.c
	$(CC) $(ALL_CFLAGS) -pthread $(LDFLAGS) -o $(AMALG)/run_tests $(TEST_OBJ) \
	    $(AMALG)/gait.o $(LDLIBS) -lm
	$(AMALG)/run_tests
	$(CC) $(CFLAGS) $(STD_CFLAGS) $(XCFLAGS) -Werror -I$(AMALG) -Iexamples -pthread $(LDFLAGS) \
	    -DGAIT_LINKED -o $(AMALG)/gait examples/gait.c examples/optimize.c examples/walk.c \
	    $(AMALG)/gait.o $(LDLIBS) -lm
	set -e; for a in "presets --eval --json" "eval --json --load 8 --incline 3" \
	        "eval --json --preset level --speed 1.2 --duration 4 --rtol 1e-7" \
	        "eval --json --integrator rkc --rtol 1e-4 --duration 4" \
	        "eval --json --terrain step:-0.1@5" "eval --json --terrain rough:0.004:0.5:12346:2 --duration 4"; do \
	    $(BUILD)/gait $$a > $(AMALG)/normal.out || [ $$? -eq 1 ]; \
	    $(AMALG)/gait $$a > $(AMALG)/amalg.out || [ $$? -eq 1 ]; \
	    cmp $(AMALG)/normal.out $(AMALG)/amalg.out; done
	@echo "check-amalgamation: same objectives to the bit"
check: check-amalgamation

# ------------------------------------------------------ MPI optimiser (issue 9)
# build/optimize-mpi: examples/optimize.c compiled a second time, with mpicc
# and -DGAIT_MPI (its MPI back-end; docs/cluster.md). Part of `make` only
# where $(MPICC) exists; `make mpi` asks for it and fails without it.
# make test runs tests/test_mpi.sh (bit-identical to build/optimize under
# mpirun -np 2 and -np 3), which skips with a message where MPI is missing;
# not in sanitized builds (Open MPI's own allocations would fail LeakSanitizer).
MPICC ?= mpicc
MPI_OPT := $(BUILD)/optimize-mpi
HAVE_MPICC := $(shell command -v $(MPICC) >/dev/null 2>&1 && echo yes)
.PHONY: mpi
ifeq ($(HAVE_MPICC),yes)
all: mpi
mpi: $(MPI_OPT)
install-tools: $(MPI_OPT)
$(MPI_OPT): examples/optimize.c $(LIB_A) $(HEADERS) $(EXAMPLE_HEADERS) $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(MPICC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) -DGAIT_MPI -pthread $(LDFLAGS) -o $@ $< \
	    $(LIB_A) $(LDLIBS) -lm
ifeq ($(findstring sanitize,$(XCFLAGS)),)
test: $(MPI_OPT)
EXAMPLE_SMOKE += sh tests/test_mpi.sh $(BUILD) $(MPI_OPT);
else
EXAMPLE_SMOKE += sh tests/test_mpi.sh $(BUILD) '' 'a sanitized build: Open MPI fails LeakSanitizer';
endif
else
mpi:
	@echo "make mpi: $(MPICC) not found (Debian: apt-get install openmpi-bin libopenmpi-dev)" >&2; exit 1
EXAMPLE_SMOKE += sh tests/test_mpi.sh $(BUILD);
endif
