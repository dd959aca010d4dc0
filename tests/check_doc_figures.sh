#!/bin/sh
# check_doc_figures.sh BUILD - figures quoted in the docs against what the
# tools print now (or the files they describe), so that they cannot go stale
# unnoticed:
#   docs/web.md    the gait-cycle percentages of the default gait (angles hip,
#                  knee, ankle; moments) against BUILD/walk's (make run), and
#                  the committed page's sizes against docs/gait.html itself
#   docs/walking.md, docs/model.md   the golden objectives against
#                  tests/golden.h and against BUILD/gait eval
#   docs/step.md   when the default gait leaves its joint range in a long
#                  run, against BUILD/gait eval --duration 60
#   docs/spec.md   the exoskeleton section quotes no figure of its own (they
#                  are results.md's, which make results writes)
# Run by make check-docs, from the top of the source tree. Exit 0 if all
# agree, 1 with one line per difference.
set -u
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad=0
fail() { echo "check_doc_figures: FAIL: $*"; bad=1; }
ok() { echo "check_doc_figures: ok   $*"; }

# --- docs/web.md: the percentages within 1 SD, as make run prints them
"$build/walk" --csv "$tmp/c.csv" --svg "$tmp/c.svg" >"$tmp/walk.txt" || fail "$build/walk did not run"
pct() { sed -n "s/^  $1  *\([0-9]*\) %.*/\1/p" "$tmp/walk.txt" | head -1; }
want="$(pct 'Hip flexion'), $(pct 'Knee flexion'), $(pct 'Ankle dorsiflexion') and $(pct 'Hip extensor moment'), $(pct 'Knee extensor moment'), $(pct 'Ankle plantarflexor moment')"
if grep -q "the ones \`make run\` prints ($want[;,)]" docs/web.md; then ok "web.md: percentages ($want)"
else fail "docs/web.md: the percentages are not make run's ($want): $(grep -o 'the ones `make run` prints ([^)]*' docs/web.md)"; fi

# --- docs/web.md: the committed snapshot's sizes, in kB (1000 bytes)
kb() { awk -v b="$1" 'BEGIN { printf "%.0f", b / 1000 }'; }
page=$(kb "$(wc -c <docs/gait.html)")
# the module: the longest run of base64 at the start of a line (the snapshot
# has its closing tag on the same line)
b64=$(awk 'length($0) > 10000' docs/gait.html | sed 's|[^A-Za-z0-9+/=].*||' |
      awk '{ if (length($0) > n) n = length($0) } END { print n + 0 }')
module=$(awk -v n="$b64" 'BEGIN { printf "%.0f", n * 3 / 4 / 1000 }')
b64=$(kb "$b64")
if grep -q "docs/gait.html\](gait.html) ($page kB" docs/web.md &&
   grep -q "committed snapshot: module $module kB (\`-Wl,--strip-all\`), $b64 kB in base64, page $page kB" docs/web.md
then ok "web.md: snapshot sizes (module $module, base64 $b64, page $page kB)"
else fail "docs/web.md: the snapshot's sizes are module $module kB, $b64 kB in base64, page $page kB"; fi

# --- the golden objectives (tests/golden.h) in walking.md and model.md
golden_default=$(sed -n 's/^#define GOLDEN_DEFAULT_OBJECTIVE .*\/\* \([0-9.]*\) \*\//\1/p' tests/golden.h)
golden_guess=$(sed -n 's/^#define GOLDEN_GUESS_OBJECTIVE .*\/\* \([0-9.]*\) \*\//\1/p' tests/golden.h)
eval_default=$("$build/gait" eval --json | sed -n 's/.*"objective": \([^,]*\),.*/\1/p')
if [ -n "$golden_default" ] && [ "$golden_default" = "$eval_default" ] &&
   grep -q "golden default is now the current default's $golden_default" docs/walking.md
then ok "walking.md: golden default $golden_default (gait eval: $eval_default)"
else fail "docs/walking.md: the golden default is $golden_default (gait eval prints $eval_default)"; fi
short=$(awk -v x="$golden_guess" 'BEGIN { printf "%.4f", x }')
if [ -n "$golden_guess" ] && grep -q "R = $short ($golden_guess, the golden" docs/model.md
then ok "model.md: the guess's R $short ($golden_guess)"
else fail "docs/model.md: the guess's golden R is $short ($golden_guess)"; fi

# --- docs/step.md: the current default in a long run
t_end=$("$build/gait" eval --duration 60 --json | sed -n 's/.*"t_end": \([^,]*\),.*/\1/p')
end=$("$build/gait" eval --duration 60 --json | sed -n 's/.*"end": "\([a-z]*\)".*/\1/p')
t1=$(awk -v x="$t_end" 'BEGIN { printf "%.1f", x }')
if [ "$end" = range ] && grep -q "leaves its joint range at $t1 s" docs/step.md; then
    ok "step.md: the default leaves its joint range at $t1 s"
elif [ "$end" = time ] && ! grep -q "leaves its joint range at" docs/step.md; then
    ok "step.md: the default walks 60 s"
else fail "docs/step.md: gait eval --duration 60 ends by '$end' at $t1 s"; fi

# --- docs/spec.md: the exoskeleton's figures are results.md's (make results
# writes them), not typed again: its examples/exo.c section quotes no
# metabolic power or change and points to results.md
exo=$(awk '/^### examples\/exo.c/ { on = 1; next } on && /^#/ { on = 0 } on' docs/spec.md)
if [ -z "$exo" ]; then fail "docs/spec.md: no section '### examples/exo.c'"
elif printf '%s\n' "$exo" | grep -Eq '[0-9] W\b|[0-9] W/kg|[+-][0-9.]+ %'; then
    fail "docs/spec.md: the exoskeleton section types figures ($(printf '%s\n' "$exo" | grep -Eo '[^ ]* [0-9.]+ W[^ ]*|[+-][0-9.]+ %' | head -3 | tr '\n' ' ')); point to results.md"
elif ! printf '%s\n' "$exo" | grep -q 'results.md'; then fail "docs/spec.md: the exoskeleton section does not point to results.md"
else ok "spec.md: the exoskeleton's figures are results.md's"; fi

[ "$bad" -eq 0 ] && echo "check_doc_figures: all figures current"
exit "$bad"
