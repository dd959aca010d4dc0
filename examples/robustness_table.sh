#!/bin/sh
# robustness_table.sh - docs/robustness.md (issue 32; `make robustness`):
# `gait robustness --json` for every shipped preset (`gait presets`) and for
# the extra gaits named on the command line, one table row each (the step
# down and up met at two phases of the stride, rough ground over the seeds,
# every F_max scaled down and up, pushes forward and backward, the runs
# used), the literature's figures beside them, and the metabolic power on
# rough ground against the flat (Voloshina et al. 2013's comparison):
# `gait eval --json` of each gait on the flat and on rough ground at 50 % and
# 100 % of its median rough limit, for every seed, over the analysed strides.
#
#   sh examples/robustness_table.sh [options] BUILD_DIR CACHE_DIR OUT_MD [[NAME=]FILE[:MODEL]...]
#
#   --quick          pass --quick to gait robustness (coarse and short)
#   --options 'OPTS' more options for gait robustness (after --quick)
#   --presets 'A B'  only these presets (default: every one of gait presets)
#   --voloshina NAME the gait of the Voloshina paragraph (default level)
#   --jobs N         gaits measured at once (default 2)
#   --force          measure every gait again, whatever its cache entry
#   --cached         measure nothing: every gait's cache entry must be current
#                    (exit 1 naming the stale or missing ones); the page is
#                    written from the cache (make robustness-check)
#
# Every gait's runs are kept in CACHE_DIR/NAME.json with a key: the sha256 of
# the gait's design vector (gait presets --show NAME, or the FILE), its model
# (gait model --show), its environment (incline, load), the tool's options and
# this script's protocol version. An entry whose key is current is used as it
# is; any other gait is measured again (about 1-2 min of CPU for a shipped
# gait). The page is made from the cache alone: the same cache, the same page.
set -eu
PROTOCOL=1              # bump when what a cache entry holds or means changes
FRACTIONS="0.5 1"       # the rough amplitudes of the metabolic runs, x the median limit
quick="" xopts="" only="" volo=level jobs=2 force=0 cached=0
usage="usage: robustness_table.sh [--quick] [--options 'OPTS'] [--presets 'A B'] [--voloshina NAME] [--jobs N] [--force] [--cached] BUILD_DIR CACHE_DIR OUT_MD [[NAME=]FILE[:MODEL]...]"
while [ $# -gt 0 ]; do
    case $1 in
    --quick) quick=--quick; shift ;;
    --options) xopts=${2?$usage}; shift 2 ;;
    --presets) only=${2?$usage}; shift 2 ;;
    --voloshina) volo=${2?$usage}; shift 2 ;;
    --jobs) jobs=${2?$usage}; shift 2 ;;
    --force) force=1; shift ;;
    --cached) cached=1; shift ;;
    --) shift; break ;;
    -*) echo "robustness_table: unknown option $1" >&2; echo "$usage" >&2; exit 2 ;;
    *) break ;;
    esac
done
[ $# -ge 3 ] || { echo "$usage" >&2; exit 2; }
build=$1 cache=$2 out=$3
shift 3
gait=$build/gait
[ -x "$gait" ] || { echo "robustness_table: no $gait (make $gait)" >&2; exit 3; }
case $jobs in ''|*[!0-9]*|0) echo "robustness_table: --jobs needs a whole number > 0" >&2; exit 2 ;; esac
opts=$(echo "$quick $xopts" | awk '{ $1 = $1; print }')
odir=$(dirname "$out")
[ -d "$odir" ] && [ -w "$odir" ] || { echo "robustness_table: cannot write $out (no writable $odir)" >&2; exit 3; }
[ "$cached" = 1 ] || mkdir -p "$cache"
[ -d "$cache" ] || { echo "robustness_table: no cache directory $cache" >&2; exit 3; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
TAB=$(printf '\t')

# ------------------------------------------------------------ the gaits
# NAME <TAB> the gait's options of the tools (with no --json)
: > "$tmp/gaits"
if [ -n "$only" ]; then list=$only; else list=$("$gait" presets --json | sed -n 's/^{"name": "\([^"]*\)".*/\1/p'); fi
for n in $list; do
    "$gait" presets --show "$n" > /dev/null 2>&1 || { echo "robustness_table: no preset $n" >&2; exit 2; }
    printf '%s\t--preset %s\n' "$n" "$n" >> "$tmp/gaits"
done
for x in "$@"; do
    case $x in *=*) n=${x%%=*}; x=${x#*=} ;; *) n="" ;; esac
    case $x in *:*) f=${x%%:*}; m=${x#*:} ;; *) f=$x; m="" ;; esac
    [ -n "$n" ] || n=$(basename "$f" .txt)
    case $n in *[!A-Za-z0-9._-]*|'') echo "robustness_table: a gait's name is letters, digits, . _ -, not '$n'" >&2; exit 2 ;; esac
    [ -r "$f" ] || { echo "robustness_table: cannot read $f" >&2; exit 3; }
    [ -z "$m" ] || [ -r "$m" ] || { echo "robustness_table: cannot read $m" >&2; exit 3; }
    if [ -n "$m" ]; then a="--params $f --model $m"; else a="--params $f"; fi
    printf '%s\t%s\n' "$n" "$a" >> "$tmp/gaits"
done
[ "$(cut -f1 "$tmp/gaits" | sort | uniq -d)" = "" ] || { echo "robustness_table: a gait named twice" >&2; exit 2; }

# the key of a gait (its options $2): what its runs depend on
keytext() {
    echo "robustness_table protocol $PROTOCOL; metabolic runs at $FRACTIONS x the median rough limit"
    echo "options: $opts"
    echo "args: $2"
    set -- $2
    case $1 in
    --preset)
        echo "environment: $("$gait" presets --json | grep "^{\"name\": \"$2\"," | sed 's/, "description".*//')"
        echo "vector:"; "$gait" presets --show "$2" | grep -v '^#'
        echo "model:"; "$gait" model --show --preset "$2" | grep -v '^#' ;;
    *)
        echo "environment: the default (level, no load)"
        echo "vector:"; grep -v '^#' "$2"
        echo "model:"
        if [ $# -ge 4 ]; then "$gait" model --show --model "$4"; else "$gait" model --show; fi | grep -v '^#' ;;
    esac
}
key() { keytext "$1" "$2" | sha256sum | cut -c1-64; }
# the key of a cache entry
cachekey() { sed -n '1s/^{"key": "\([0-9a-f]*\)".*/\1/p' "$1" 2>/dev/null; }

# ------------------------------------------------------------- measuring
# a field of one-line JSON: jfirst TEXT KEY (the text of the first "KEY": value)
jfirst() { printf '%s\n' "$1" | awk -v k="\"$2\": " '{ i = index($0, k); if (!i) exit; s = substr($0, i + length(k)); sub(/[,}].*/, "", s); print s }'; }
# the fields of gait eval --json a metabolic record keeps, as JSON text
EVAL_FIELDS="end t_end strides strides_speed strides_metabolic_w basal_w body_mass_kg cot_strides_j_per_kg_m cot_basal_strides_j_per_kg_m"
evalrec() { # FRACTION AMPLITUDE SEED TERRAIN DURATION ARGS
    # shellcheck disable=SC2086
    "$gait" eval --json $6 --terrain "$4" --duration "$5" > "$w.eval" 2> "$w.err" || [ $? -eq 1 ] ||
        { echo "robustness_table: $n: gait eval --json $6 --terrain $4 --duration $5: $(cat "$w.err")" >&2; return 1; }
    r=$(tr -d '\n' < "$w.eval")
    printf '  {"fraction": %s, "amplitude": %s, "seed": %s, "terrain": "%s", "duration": %s' "$1" "$2" "$3" "$4" "$5"
    for fld in $EVAL_FIELDS; do printf ', "%s": %s' "$fld" "$(jfirst "$r" "$fld")"; done
    printf '}'
}
cmdof0() { if [ -n "$opts" ]; then echo "gait robustness --json $opts $1"; else echo "gait robustness --json $1"; fi; }
measure() { # NAME ARGS KEY
    n=$1 a=$2 k=$3 w=$tmp/m_$1
    # shellcheck disable=SC2086
    "$gait" robustness --json $opts $a > "$w.rb" 2> "$w.err" || [ $? -eq 1 ] ||
        { echo "robustness_table: $n: gait robustness failed: $(cat "$w.err")" >&2; return 1; }
    rb=$(tr -d '\n' < "$w.rb")
    {
        printf '{"key": "%s", "gait": "%s", "args": "%s", "options": "%s", "protocol": %s,\n' "$k" "$n" "$a" "$opts" "$PROTOCOL"
        printf ' "robustness": %s,\n' "$rb"
        printf ' "metabolic": ['
        if [ "$(jfirst "$rb" ok)" = true ]; then
            d=$(awk -v a="$(jfirst "$rb" t_edge)" -v b="$(jfirst "$rb" rough_walk)" 'BEGIN { printf "%.17g", a + b }')
            x0=$(jfirst "$rb" rough_start) cell=$(jfirst "$rb" cell) med=$(jfirst "$rb" rough_median)
            seeds=$(printf '%s\n' "$rb" | grep -o '"seed": [0-9]*' | wc -l | tr -d ' ')
            printf '\n'
            evalrec 0 0 0 flat "$d" "$a" || return 1
            for f in $FRACTIONS; do
                amp=$(awk -v f="$f" -v m="$med" 'BEGIN { printf "%.17g", f * m }')
                [ "$(awk -v v="$amp" 'BEGIN { print (v > 0) }')" = 1 ] || continue
                s=1
                while [ "$s" -le "$seeds" ]; do
                    printf ',\n'
                    evalrec "$f" "$amp" "$s" "rough:$amp:$cell:$s:$x0" "$d" "$a" || return 1
                    s=$((s + 1))
                done
            done
        fi
        printf ']}\n'
    } > "$w.json" || { echo "robustness_table: $n: a metabolic run failed" >&2; return 1; }
    mv "$w.json" "$cache/$n.json"
    echo "robustness_table: $n measured ($(jfirst "$rb" wall_s) s wall for gait robustness)" >&2
}

: > "$tmp/todo"
stale=""
while IFS="$TAB" read -r n a; do
    k=$(key "$n" "$a")
    printf '%s\t%s\n' "$n" "$k" >> "$tmp/keys"
    if [ "$force" = 0 ] && [ "$(cachekey "$cache/$n.json")" = "$k" ]; then
        echo "robustness_table: $n: cached ($cache/$n.json)" >&2
    elif [ "$cached" = 1 ]; then
        if [ -f "$cache/$n.json" ]; then stale="$stale $n (key changed)"; else stale="$stale $n (no entry)"; fi
    else
        printf '%s\t%s\t%s\n' "$n" "$a" "$k" >> "$tmp/todo"
    fi
done < "$tmp/gaits"
if [ -n "$stale" ]; then
    echo "robustness_table: not current in $cache:$stale; run make robustness" >&2
    exit 1
fi
set --
while IFS="$TAB" read -r n a k; do
    echo "robustness_table: $n: measuring ($(cmdof0 "$a"))" >&2
    measure "$n" "$a" "$k" > /dev/null &
    set -- "$@" $!
    if [ $# -ge "$jobs" ]; then wait "$1" || { echo "robustness_table: a measure failed" >&2; exit 1; }; shift; fi
done < "$tmp/todo"
for p in "$@"; do wait "$p" || { echo "robustness_table: a measure failed" >&2; exit 1; }; done
for f in "$cache"/*.json; do
    [ -f "$f" ] || continue
    cut -f1 "$tmp/gaits" | grep -qx "$(basename "$f" .json)" ||
        echo "robustness_table: note: $f is no gait of this page (left as it is)" >&2
done

# ------------------------------------------------------------- the page
# One TSV row per gait from its cache entry (awk reads the JSON text: the
# tool's number texts are kept, formatted only here).
: > "$tmp/rows"
: > "$tmp/met"
while IFS="$TAB" read -r n a; do
    awk -v n="$n" -v a="$a" -v out="$tmp/met" '
    function v(s, k,   i, r) { i = index(s, "\"" k "\": "); if (!i) return ""
        r = substr(s, i + length(k) + 4); sub(/[],}].*/, "", r); gsub(/"/, "", r); return r }
    function arr(s, k,   i, r) { i = index(s, "\"" k "\": ["); if (!i) return ""
        r = substr(s, i + length(k) + 5); sub(/\].*/, "", r); gsub(/[" ]/, "", r); return r }
    function after(s, k,   i) { i = index(s, "\"" k "\": "); return i ? substr(s, i) : "" }
    function last(s, k,   i, r) { r = s; while ((i = index(r, "\"" k "\": "))) { r = substr(r, i + 1) }
        return v("\"" r, k) }
    NR == 1 { key = v($0, "key") }
    /^ "robustness": / { rb = $0 }
    /^  \{"fraction": / { printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", n, v($0, "fraction"),
        v($0, "amplitude"), v($0, "seed"), v($0, "terrain"), v($0, "duration"), v($0, "end"),
        v($0, "strides_speed"), v($0, "strides_metabolic_w"), v($0, "basal_w"), v($0, "body_mass_kg"),
        v($0, "strides") >> out }
    END {
        if (rb == "") { print "robustness_table: " n ": no robustness record in its cache entry" > "/dev/stderr"; exit 1 }
        seeds = ""; ns = 0; s = rb
        while ((i = index(s, "\"seed\": "))) { s = substr(s, i + 8); ns++
            seeds = seeds (ns > 1 ? " " : "") v(s, "walked") "/" v(s, "failed") }
        split(arr(rb, "edge"), e, ","); split(arr(rb, "edge_leg"), lg, ",")
        printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s", n, a, key, v(rb, "ok"), v(rb, "incline_deg"),
            v(rb, "load_kg"), v(rb, "settle"), v(rb, "past"), v(rb, "rough_walk"), v(rb, "cell"), v(rb, "t_edge")
        printf "\t%s\t%s\t%s\t%s", e[1], e[2], lg[1], lg[2]
        split("step_down_0 step_down_1 step_up_0 step_up_1 fmax_weaker fmax_stronger", b, " ")
        for (j = 1; j <= 6; j++) { s = after(rb, b[j]); printf "\t%s\t%s\t%s", v(s, "walked"), v(s, "failed"), v(s, "runs") }
        printf "\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", v(rb, "rough_start"), v(rb, "rough_min"),
            v(rb, "rough_median"), v(rb, "push_forward"), v(rb, "push_forward_fail"), v(rb, "push_backward"),
            v(rb, "push_backward_fail"), last(rb, "runs"), ns, seeds
    }' "$cache/$n.json" >> "$tmp/rows"
done < "$tmp/gaits"
# columns of rows: 1 name 2 args 3 key 4 ok 5 incline 6 load 7 settle 8 past 9 rough_walk 10 cell
# 11 t_edge 12 edge0 13 edge1 14 leg0 15 leg1, then walked/failed/runs: 16-18 down0 19-21 down1
# 22-24 up0 25-27 up1 28-30 weaker 31-33 stronger; 34 rough_start 35 rough_min 36 rough_median
# 37 push_fwd 38 push_fwd_fail 39 push_back 40 push_back_fail 41 runs 42 seeds 43 per-seed walked/failed
# columns of met: 1 name 2 fraction 3 amplitude 4 seed 5 terrain 6 duration 7 end 8 strides_speed
# 9 strides_metabolic_w 10 basal_w 11 body_mass_kg 12 strides

# the options of the runs (one line per distinct setting)
settings=$(awk -F"$TAB" '$4 == "true" { print "settle " $7 " s, past " $8 " s, rough ground walked " $9 " s, cell " $10 " m, " $42 " seeds" }' "$tmp/rows" | sort -u)
cmdof() { # NAME: the command of its row
    awk -F"$TAB" -v n="$1" -v o="$opts" '$1 == n { printf "gait robustness --json%s %s", (o == "" ? "" : " " o), $2 }' "$tmp/rows"
}

{
echo "# Off the plane: steps, rough ground, strength and pushes, per gait"
echo
echo "<!-- GENERATED by examples/robustness_table.sh (make robustness) from the runs cached in"
echo "     docs/runs/robustness/; do not edit: make robustness measures what changed and writes it again. -->"
echo
echo "How much each gait takes off the plane before it falls, measured by \`gait robustness\` (the protocol:"
echo "[terrain.md](terrain.md#robustness), \`examples/robustness.h\`). Every shipped preset (\`gait presets\`) and"
echo "the extra gaits of \`make robustness\`, each in its own environment and with its own model. Each figure is"
echo "found by doubling a perturbation's size from a small one until a run fails, then bisecting between the"
echo "largest walked and the smallest failed:"
echo
echo "- **step down, step up**: a step met at two phases of the stride, its edge three quarters of the way from"
echo "  the stance foot's ball to where the level run's next heel lands, for the first step after the settle and"
echo "  for the next one, so that first one leg and then the other (R, L) lands first on the new level; walked"
echo "  the *past* time after the first heel strike after the settle; tolerance 5 mm (1 cm with \`--quick\`);"
echo "- **rough ground**: heights uniform in [-A, A] every *cell* m from where that heel struck (peak to peak 2A),"
echo "  walked the *rough* time, for seeds 1, 2, ...: the largest A of each, their smallest and median;"
echo "- **F_max**: every muscle's F_max scaled by one factor from t = 0 (weaker, stronger), walked settle + past;"
echo "- **pushes**: 0.1 s forward and backward on the trunk at right mid-stance after the settle, recovered"
echo "  within 20 s (\`gait_stability_push\`, as \`gait stability\`); a push of F N for 0.1 s is an impulse of"
echo "  0.1 F N s."
echo
echo "Walking is not monotone in a perturbation's size (a larger step may be walked where a smaller one fell):"
echo "each figure is one bracketed boundary, with the smallest size found to fail beside it in the second"
echo "table, not a proof that every smaller one is walked. A 0 is a gait that fell at the first size tried"
echo "(5 mm for a step, 1 mm of A, 0.5 % of F_max). The settings of these runs:"
echo
printf '%s\n' "$settings" | sed 's/^/- /'
echo
echo "## The gaits beside the literature"
echo
echo "| gait | incline, load | step down, R / L first (cm) | step up, R / L first (cm) | rough A, smallest / median over the seeds (mm) | F_max weaker / stronger (%) | push forward (N; N s) | push backward (N; N s) | runs |"
echo "|---|---|---|---|---|---|---|---|---|"
awk -F"$TAB" '
function cm(x) { return sprintf("%.4g", 100 * x) }
function pair(w0, l0, w1, l1) { return cm(w0) " " substr(toupper(l0), 1, 1) " / " cm(w1) " " substr(toupper(l1), 1, 1) }
function push(f, fwd) { return fwd < 0 ? "not measured" : sprintf("%.4g; %.3g", f, 0.1 * f) }
{
    cond = sprintf("%g deg, %g kg", $5, $6)
    if ($4 != "true") { printf "| %s | %s | the level run falls before the measures end: nothing measured | | | | | | %s |\n", $1, cond, $41; next }
    printf "| %s | %s | %s | %s | %s / %s | %s / %s | %s | %s | %s |\n", $1, cond, pair($16, $14, $19, $15),
        pair($22, $14, $25, $15), sprintf("%.4g", 1000 * $35), sprintf("%.4g", 1000 * $36),
        sprintf("%.4g", 100 * $28), sprintf("%.4g", 100 * $31), push($37, $37), push($39, $37), $41
}' "$tmp/rows"
echo "| *literature:* Geyer-Herr reflex walker, unexpected step-down (Schreff et al. 2022; Bunz et al. 2023) | level | about 3 | | | | | | |"
echo "| *literature:* the same with a preactivation reflex | level | about 10 | | | | | | |"
echo "| *literature:* the same with an anticipatory gain change | level | 21 | | | | | | |"
echo "| *literature:* people, unseen curbs | level | 10 | | | | | | |"
echo "| *literature:* people on uneven terrain at 1.0 m/s, +28 % net metabolic power (Voloshina et al. 2013) | level | | | heights varying by up to 2.5 cm (2A = 25 mm, A = 12.5 mm) | | | | |"
echo "| *literature:* SCONE's example scenarios, training pushes on the torso | level | | | | | 100-150 N for 0.1 s; 10-15 N s | | |"
echo
echo "\"R / L first\": the leg that lands first on the new level, for the step placed in the first and in the"
echo "second stride after the settle. \"runs\": the simulations of the bisections (the pushes' own runs not"
echo "counted). The reflex-model figures were measured by lowering the ground after some strides and raising the"
echo "drop until the model falls, close to our step down (the step in our runs comes unannounced too: the"
echo "controller does not see the ground)."
echo
echo "## Both ends of every bracket"
echo
echo "Largest walked (smallest failed; \"none\" if none failed up to the largest size tried: 64 cm for a step,"
echo "20 cm of A, F_max -64 % and +100 %, pushes 2000 N); the step's edges along the ground; rough ground per seed."
echo
echo "| gait | edges (m) | step down R / L (cm) | step up R / L (cm) | rough A per seed (mm) | F_max weaker (%) | F_max stronger (%) | push forward (N) | push backward (N) |"
echo "|---|---|---|---|---|---|---|---|---|"
awk -F"$TAB" '
function fl(f, sc) { return f < 0 ? "none" : sprintf("%.4g", sc * f) }
function b(w, f, sc) { return sprintf("%.4g", sc * w) " (" fl(f, sc) ")" }
function pu(w, f, fwd) { return fwd < 0 ? "not measured" : sprintf("%.4g (%.4g)", w, f) }
$4 == "true" {
    n = split($43, s, " "); rough = ""
    for (i = 1; i <= n; i++) { split(s[i], wf, "/"); rough = rough (i > 1 ? ", " : "") b(wf[1], wf[2], 1000) }
    printf "| %s | %.3f %s, %.3f %s | %s / %s | %s / %s | %s | %s | %s | %s | %s |\n", $1, $12,
        substr(toupper($14), 1, 1), $13, substr(toupper($15), 1, 1), b($16, $17, 100), b($19, $20, 100),
        b($22, $23, 100), b($25, $26, 100), rough, b($28, $29, 100), b($31, $32, 100), pu($37, $38, $37), pu($39, $40, $37)
}' "$tmp/rows"
echo
echo "## Metabolic power on rough ground: against Voloshina et al. 2013"
echo
echo "Voloshina et al. 2013 (J Exp Biol) measured people walking at 1.0 m/s on terrain whose heights varied by up"
echo "to 2.5 cm: +28 % net metabolic power against the flat. Here every gait is run (\`gait eval --json\`) on the"
echo "flat and on rough ground at 50 % and 100 % of its median rough limit (the table above) for every seed, on"
echo "the robustness runs' ground and for their duration (rough ground from the heel strike after the settle,"
echo "walked the rough time). The figures are the mean over the analysed strides (\`strides_metabolic_w\`, the"
echo "muscles' metabolic power, strides 3 on, and with \`basal_w\` added; per kg of \`body_mass_kg\`), the mean"
echo "over the seeds that walked the whole run (a run that falls is not averaged); the rise is against the same"
echo "gait on the flat. The muscles' power without basal is the closer to Voloshina's net power (gross less"
echo "standing). The analysed strides (from the 3rd) include those of the settle, on the flat, before the"
echo "rough ground starts (the last column: its start and the run's end): the rise on the rough ground alone is"
echo "larger, by about the flat strides' share of the analysed time. Our ground is linear between random heights"
echo "every cell m, not Voloshina's blocks."
echo
echo "| gait | ground | A (mm) | 2A (mm) | seeds walked | speed over the strides (m/s) | metabolic (W/kg) | with basal (W/kg) | rise | rise with basal | rough ground from (s) / run (s) |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
awk -F"$TAB" -v rows="$tmp/rows" '
BEGIN { while ((getline l < rows) > 0) { split(l, c, "\t"); tedge[c[1]] = c[11] } }
function mean(a, k) { return k ? a / k : 0 }
{ key = $1 SUBSEP $2; if (!(key in seen)) { seen[key] = 1; order[++no] = key; gname[key] = $1; fr[key] = $2; amp[key] = $3; dur[key] = $6 }
  tot[key]++
  if ($7 == "time" && $12 > 0) { ok[key]++; sp[key] += $8; m[key] += $9 / $11; mb[key] += ($9 + $10) / $11 } }
END {
    for (i = 1; i <= no; i++) {
        k = order[i]; g = gname[k]; f = k; flat = g SUBSEP "0"
        ground = fr[k] == 0 ? "flat" : sprintf("rough, %g %% of the median", 100 * fr[k])
        if (!ok[k]) { printf "| %s | %s | %s | %s | 0 of %d | | | | | | %.3f / %.4g |\n", g, ground,
            fr[k] == 0 ? "0" : sprintf("%.4g", 1000 * amp[k]), fr[k] == 0 ? "0" : sprintf("%.4g", 2000 * amp[k]), tot[k], tedge[g], dur[k]; continue }
        mm = mean(m[k], ok[k]); mbb = mean(mb[k], ok[k])
        rise = rb = ""
        if (fr[k] != 0 && ok[flat]) { rise = sprintf("%+.1f %%", 100 * (mm / mean(m[flat], ok[flat]) - 1))
            rb = sprintf("%+.1f %%", 100 * (mbb / mean(mb[flat], ok[flat]) - 1)) }
        printf "| %s | %s | %s | %s | %d of %d | %.3f | %.3f | %.3f | %s | %s | %.3f / %.4g |\n", g, ground,
            fr[k] == 0 ? "0" : sprintf("%.4g", 1000 * amp[k]), fr[k] == 0 ? "0" : sprintf("%.4g", 2000 * amp[k]),
            ok[k], tot[k], mean(sp[k], ok[k]), mm, mbb, rise, rb, tedge[g], dur[k]
    }
}' "$tmp/met"
echo
# the paragraph: the Voloshina gait's figures and the largest rough ground of any gait
awk -F"$TAB" -v g="$volo" -v rows="$tmp/rows" -v fractions="$FRACTIONS" '
BEGIN { while ((getline l < rows) > 0) { split(l, c, "\t"); if (c[4] != "true") continue
            if (c[36] + 0 > best) { best = c[36] + 0; bestg = c[1] }
            n = split(c[43], s, " "); for (i = 1; i <= n; i++) { split(s[i], wf, "/"); if (wf[1] + 0 > top) { top = wf[1] + 0; topg = c[1] } }
            if (c[1] == g) { have = 1; gmin = c[35]; gmed = c[36]; gseeds = c[42] } } }
$1 == g { k = $2; tot[k]++; amp[k] = $3; if ($7 == "time" && $12 > 0) { ok[k]++; sp[k] += $8; m[k] += $9 / $11; mb[k] += ($9 + $10) / $11 } }
END {
    if (!have || !ok["0"]) { printf "(The Voloshina comparison names the gait %s, which is not on this page, fell on the flat or has no flat run.)\n", g; exit }
    f0 = m["0"] / ok["0"]; fb = mb["0"] / ok["0"]
    # 2.5 cm read as the peak to peak 2A (A = 12.5 mm), the more generous reading, and as A
    printf "%s Voloshina'"'"'s terrain varied by up to 2.5 cm: peak to peak 2A = 25 mm on our ground (A = 12.5 mm),",
        (2 * gmed < 0.025 ? "**The comparison at 2.5 cm is not possible yet.**" : "**The comparison.**")
    printf " or A = 25 mm if read as the amplitude. The gait of the comparison, %s, walks the flat at %.3f m/s over", g, sp["0"] / ok["0"]
    printf " the analysed strides (Voloshina: 1.0 m/s) at %.3f W/kg (%.3f with basal), and rough ground up to A = %.4g mm", f0, fb, 1000 * gmin
    printf " (the smallest of its limits over %d seeds) and %.4g mm (their median; 2A = %.4g mm)", gseeds, 1000 * gmed, 2000 * gmed
    if (2 * gmed < 0.025) printf ": 2.5 cm peak to peak is %.2g times its median limit.", 0.025 / (2 * gmed)
    else printf "."
    printf " Of all the gaits here, the largest median limit is A = %.4g mm (%s; 2A = %.4g mm)", 1000 * best, bestg, 2000 * best
    printf " and the largest A walked for any one seed %.4g mm (%s; 2A = %.4g mm)", 1000 * top, topg, 2000 * top
    if (2 * best < 0.025) printf ": 2.5 cm peak to peak is beyond the median limit of every gait on this page%s.",
        (2 * top >= 0.025 ? " (single seeds of " topg " walk it)" : "")
    else printf "."
    nf = split(fractions, fr, " ")
    for (j = 1; j <= nf; j++) {
        k = fr[j]; if (!(k in tot)) continue
        if (!ok[k]) { printf " At A = %.4g mm (%g %% of its median) none of the %d seeds walked the whole run.", 1000 * amp[k], 100 * k, tot[k]; continue }
        printf " At A = %.4g mm (2A = %.4g mm, %g %% of its median; %d of %d seeds walked the whole run) the muscles'"'"' metabolic power of %s over the strides is %+.1f %% against the flat (%.3f W/kg), %+.1f %% with basal (%.3f W/kg), at %.3f m/s.",
            1000 * amp[k], 2000 * amp[k], 100 * k, ok[k], tot[k], g, 100 * (m[k] / ok[k] / f0 - 1), m[k] / ok[k],
            100 * (mb[k] / ok[k] / fb - 1), mb[k] / ok[k], sp[k] / ok[k]
    }
    printf " Voloshina et al. 2013: +28 %% net metabolic power at 2.5 cm, 1.0 m/s.\n"
}' "$tmp/met"
echo
echo "## Reproducing a row"
echo
echo "Each row is the command below (\`gait\` is \`build/gait\`); its metabolic rows are \`gait eval --json\` of the"
echo "same gait options with \`--terrain\` and \`--duration\` from the \`metabolic\` records of its cache entry"
echo "\`docs/runs/robustness/NAME.json\` (\`--terrain flat\` for the flat; \`rough:A:CELL:SEED:X0\`, every number"
echo "to 17 digits). The key is the sha256 of what the runs depend on: the design vector (\`gait presets --show"
echo "NAME\` or the file), the model (\`gait model --show\`), the environment, the options and the protocol."
echo
echo "| gait | command | key |"
echo "|---|---|---|"
while IFS="$TAB" read -r n a; do
    k=$(awk -F"$TAB" -v n="$n" '$1 == n { print substr($3, 1, 12) }' "$tmp/rows")
    echo "| $n | \`$(cmdof "$n")\` | \`$k\` |"
done < "$tmp/gaits"
echo
echo '```sh'
echo 'make robustness          # measures the gaits whose key changed (1-2 min of CPU each), writes this page'
echo 'make robustness-check    # this page again from the cache, compared (no simulation)'
echo '```'
} > "$tmp/page.md"
mv "$tmp/page.md" "$out"
