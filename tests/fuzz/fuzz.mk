# tests/fuzz/fuzz.mk - the libFuzzer targets (docs/hardening.md); included
# from the Makefile (GNU make).
#
#   make fuzz-build       $(BUILD)/fuzz/fuzz_eval, fuzz_parse, fuzz_spec and fuzz_terrain
#   make fuzz             builds them, then runs each for FUZZ_SECONDS (60) s
#   make fuzz FUZZ_SECONDS=600 FUZZ_OPTIONS='-rss_limit_mb=4096'
#   make check-fuzz       each for FUZZ_CHECK_SECONDS (10) s, part of make
#                         check; skipped with the reason without clang's libFuzzer
#
# Needs clang with libFuzzer (FUZZ_CC, clang 14 tested). Each target links
# the library sources compiled with -fsanitize=fuzzer,address,undefined. A
# run starts from the committed seed corpus tests/fuzz/corpus/<target>/ and
# writes the inputs it finds to $(BUILD)/fuzz/corpus_<target>/ (never to the
# committed corpus). A failing input is saved as $(BUILD)/fuzz/<target>-crash-*
# and the run stops with an error: minimise it (fuzz_<target> -minimize_crash=1
# -runs=10000 FILE), copy it to tests/fuzz/regress/<target>-<what>.bin, and
# tests/test_hostile.c replays it from then on.

BUILD ?= build
FUZZ_CC ?= clang
FUZZ_SECONDS ?= 60
FUZZ_CFLAGS ?= -g -O2
FUZZ_SANITIZE ?= -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
FUZZ_OPTIONS ?=
FUZZ_DIR = $(BUILD)/fuzz
FUZZ_TARGETS := eval parse spec terrain
FUZZ_CHECK_SECONDS ?= 10
FUZZ_LIB_SRC := $(sort $(wildcard src/*.c))
FUZZ_DEPS := gait.h $(wildcard src/*.h src/*.def) $(wildcard tests/fuzz/*.h)

.PHONY: fuzz fuzz-build check-fuzz

fuzz-build: $(FUZZ_TARGETS:%=$(BUILD)/fuzz/fuzz_%) $(FUZZ_TARGETS:%=$(FUZZ_DIR)/%.dict)

# The dictionaries: the committed tokens, and the names from the library's
# own tables (the design variables, the env keys, the model's fields), so a
# new name is in them without an edit here.
$(FUZZ_DIR)/eval.dict: tests/fuzz/eval.dict
	@mkdir -p $(@D)
	cp tests/fuzz/eval.dict $@
$(FUZZ_DIR)/parse.dict: tests/fuzz/parse.dict src/params.def src/env_fields.def
	@mkdir -p $(@D)
	{ cat tests/fuzz/parse.dict; \
	  sed -n 's/^X(\([A-Za-z0-9_]*\),.*/"\1 "/p' src/params.def; \
	  sed -n 's/^E(\([a-z_0-9]*\),.*/"\1="/p' src/env_fields.def; } > $@
$(FUZZ_DIR)/terrain.dict: tests/fuzz/terrain.dict
	@mkdir -p $(@D)
	cp tests/fuzz/terrain.dict $@
$(FUZZ_DIR)/spec.dict: tests/fuzz/spec.dict src/spec_fields.def
	@mkdir -p $(@D)
	{ cat tests/fuzz/spec.dict; sed -n 's/^F("\([^"]*\)".*/"\1 "/p' src/spec_fields.def; } > $@

$(BUILD)/fuzz/fuzz_%: tests/fuzz/fuzz_%.c $(FUZZ_LIB_SRC) $(FUZZ_DEPS)
	@mkdir -p $(@D)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -std=c99 -ffp-contract=off $(FUZZ_SANITIZE) -I. \
	    -o $@ $< $(FUZZ_LIB_SRC) -lm

# -max_total_time bounds each run; one process per target (the machine may be
# busy), seeded with the committed corpus and the target's dictionary
# (tests/fuzz/<target>.dict: edge doubles, names, number spellings).
fuzz: fuzz-build
	@set -e; for t in $(FUZZ_TARGETS); do \
	    mkdir -p $(FUZZ_DIR)/corpus_$$t; \
	    echo "fuzz_$$t: $(FUZZ_SECONDS) s"; \
	    $(FUZZ_DIR)/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	        -artifact_prefix=$(FUZZ_DIR)/$$t- -dict=$(FUZZ_DIR)/$$t.dict $(FUZZ_OPTIONS) \
	        $(FUZZ_DIR)/corpus_$$t tests/fuzz/corpus/$$t; \
	done

# make check: every target for a short fixed time where $(FUZZ_CC) links
# libFuzzer (-fsanitize=fuzzer); skipped with the reason where it does not.
check-fuzz:
	@mkdir -p $(FUZZ_DIR)
	@if ! command -v $(FUZZ_CC) >/dev/null 2>&1; then \
	    echo "check-fuzz: $(FUZZ_CC) not found, skipped (Debian: apt-get install clang)"; \
	elif ! printf 'int LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n);\nint LLVMFuzzerTestOneInput(const unsigned char *d, unsigned long n) { (void)d; (void)n; return 0; }\n' \
	        > $(FUZZ_DIR)/probe.c || \
	     ! $(FUZZ_CC) -fsanitize=fuzzer -o $(FUZZ_DIR)/probe $(FUZZ_DIR)/probe.c >/dev/null 2>&1; then \
	    echo "check-fuzz: $(FUZZ_CC) cannot link libFuzzer (-fsanitize=fuzzer), skipped (Debian: apt-get install clang, whose package has it)"; \
	else \
	    $(MAKE) --no-print-directory fuzz FUZZ_SECONDS=$(FUZZ_CHECK_SECONDS) && \
	    echo "check-fuzz: $(FUZZ_TARGETS) ran $(FUZZ_CHECK_SECONDS) s each without a failure"; \
	fi
