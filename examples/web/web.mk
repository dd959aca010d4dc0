# examples/web/web.mk - the browser page (docs/web.md); included from the
# Makefile (GNU make).
#
#   make web          $(BUILD)/web/gait.html: one self-contained page (module
#                     embedded in base64, script inline); open it from disk
#   make check-web    headless Chromium runs the page (tests/web/check_web.py;
#                     without chromium: check-web-node where node exists,
#                     else skipped)
#   make check-web-node  the page's module and script in Node against a stub
#                     DOM (tests/web/check_web_node.js; skipped without node)
#   make web-docs     check-web, then copies the page and a screenshot of it
#                     to docs/ (the committed snapshot; docs/web.md)
#
# The module is the library's sources and examples/web/web.c compiled for
# wasm32-wasi by clang with the wasi-libc sysroot and lld (Debian: clang-14,
# lld-14, wasi-libc, libclang-rt-14-dev-wasm32). It is a WASI "reactor" (no
# main) that imports nothing. $(BUILD)/web/native is the same shim built
# natively; its objective bits go into the page and are compared by the test.

WEB_CC ?= clang-14
WEB_CFLAGS ?= -O3
# A 1 MiB stack placed first in memory (gait_eval needs about 42 kB natively; wasm has
# no guard page, and a stack in front of the data traps on overflow instead of
# overwriting it).
WEB_FLAGS = --target=wasm32-wasi -mexec-model=reactor -std=c99 -pedantic -Wall -Wextra \
            -ffp-contract=off $(XCFLAGS) -I. -Wl,--strip-all -Wl,-z,stack-size=1048576 \
            -Wl,--stack-first
WEB_SRC := $(sort $(wildcard src/*.c)) examples/web/web.c
WEB_DEPS := $(HEADERS) examples/data/bovi2011_medium.h examples/gaitcycle.h examples/web/web.mk
WEB_DIR = $(BUILD)/web
CHROMIUM ?= chromium
PYTHON ?= python3
NODE ?= node

.PHONY: web check-web check-web-node web-docs

# Can $(WEB_CC) build a wasm32-wasi module (the wasi-libc sysroot, lld and
# the wasm32 builtins)? A probe of one function that includes <stdio.h>; its
# errors in $(WEB_DIR)/probe.log. Without it the page cannot be built: make
# web fails with this reason, make check-web skips the page with it.
WEB_NEEDS = Debian: apt-get install clang-14 lld-14 wasi-libc libclang-rt-14-dev-wasm32
web_probe = mkdir -p $(WEB_DIR) && \
    printf '\043include <stdio.h>\nint gait_web_probe(void) { return EOF; }\n' \
        > $(WEB_DIR)/probe.c && \
    $(WEB_CC) $(WEB_FLAGS) -o $(WEB_DIR)/probe.wasm $(WEB_DIR)/probe.c > $(WEB_DIR)/probe.log 2>&1
web_why = $(WEB_CC) cannot build for wasm32-wasi ($$(grep -m1 -i 'error' $(WEB_DIR)/probe.log || \
    echo "see $(WEB_DIR)/probe.log"); $(WEB_NEEDS))

web: $(WEB_DIR)/gait.html

$(WEB_DIR)/gait.wasm: $(WEB_SRC) $(WEB_DEPS)
	@mkdir -p $(@D)
	@if ! { $(web_probe); }; then echo "web: $(web_why)" >&2; exit 1; fi
	$(WEB_CC) $(WEB_CFLAGS) $(WEB_FLAGS) -o $@ $(WEB_SRC)

$(WEB_DIR)/native: tests/web/native.c examples/web/web.c examples/gaitcycle.h $(LIB_A) $(WEB_DEPS) \
                  $(FLAGS_STAMP)
	@mkdir -p $(@D)
	$(CC) $(ALL_CPPFLAGS) $(ALL_CFLAGS) $(LDFLAGS) -o $@ tests/web/native.c \
	    examples/web/web.c $(LIB_A) $(LDLIBS) -lm

$(WEB_DIR)/native.txt: $(WEB_DIR)/native docs/runs/decline5.txt
	$(WEB_DIR)/native > $@

# The page: page.html with the module (base64), gait.js and the native bits
# put in (sed's r command reads a file in place of the placeholder line).
$(WEB_DIR)/gait.html: examples/web/page.html examples/web/gait.js $(WEB_DIR)/gait.wasm \
                      $(WEB_DIR)/native.txt
	base64 -w0 $(WEB_DIR)/gait.wasm > $(WEB_DIR)/gait.b64
	hex=$$(sed -n 's/^objective_hex //p' $(WEB_DIR)/native.txt); \
	sed -e '/^@GAIT_WASM_BASE64@$$/{r $(WEB_DIR)/gait.b64' -e 'd' -e '}' \
	    -e '/^@GAIT_JS@$$/{r examples/web/gait.js' -e 'd' -e '}' \
	    -e "s/@GAIT_NATIVE_HEX@/$$hex/" examples/web/page.html > $@
	@echo "web: $@ ($$(wc -c < $@) bytes; module $$(wc -c < $(WEB_DIR)/gait.wasm) bytes)"

# native.txt first: tests/web/native.c's checks (bits, the model sliders, the
# stride analysis) need neither chromium nor node
check-web: $(WEB_DIR)/native.txt
	@if ! { $(web_probe); }; then \
	    echo "check-web: the page is not built and not checked, skipped: $(web_why); the native checks ran"; \
	elif ! command -v $(CHROMIUM) >/dev/null 2>&1; then \
	    echo "check-web: $(CHROMIUM) not installed, skipped (check-web-node instead)"; \
	    $(MAKE) check-web-node; \
	elif ! command -v $(PYTHON) >/dev/null 2>&1; then \
	    echo "check-web: $(PYTHON) not installed, skipped"; \
	else \
	    set -e; $(MAKE) $(WEB_DIR)/gait.html $(LIB_A); \
	    $(PYTHON) tests/web/check_web.py --chromium '$(CHROMIUM)' --nm '$(NM)' \
	        --page $(WEB_DIR)/gait.html --native $(WEB_DIR)/native.txt \
	        --lib $(LIB_A) --out $(BUILD) $(WEB_CHECK_ARGS); \
	fi

check-web-node:
	@if ! command -v $(NODE) >/dev/null 2>&1; then \
	    echo "check-web-node: $(NODE) not installed, skipped"; \
	elif ! { $(web_probe); }; then \
	    echo "check-web-node: the page is not built, skipped: $(web_why)"; \
	else \
	    set -e; $(MAKE) $(WEB_DIR)/gait.html; \
	    $(NODE) tests/web/check_web_node.js $(WEB_DIR)/gait.html $(WEB_DIR)/native.txt; \
	fi

web-docs:
	$(MAKE) check-web WEB_CHECK_ARGS='--docs docs'
	@test -f docs/gait.html || { echo "web-docs: needs chromium and python3" >&2; exit 1; }
