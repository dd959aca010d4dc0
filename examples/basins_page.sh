#!/bin/sh
# basins_page.sh BUILD [--check] - the generated tables of docs/basins.md
# (issue 30; make basins, make basins-check): each block between
# <!-- gen:basins-NAME --> and <!-- /gen:basins-NAME --> is replaced by the
# output of examples/basins_table.sh or examples/basins_terms.sh for the
# committed runs listed here; the prose around them is the page's own. With
# --check the page is left alone and the script fails if a block differs.
set -eu
build=${1:?usage: basins_page.sh BUILD [--check]}
check=${2:-}
page=docs/basins.md
E=docs/runs/ensemble
T=docs/runs/track
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sh examples/basins_table.sh "$build" \
    "shipped level (level_v2_cont 2904)=$E/level_v2_cont_s2904.verified.txt" \
    "level_v2_cont 2901=$E/level_v2_cont_s2901.verified.txt" \
    "level_v2_cont 2902=$E/level_v2_cont_s2902.verified.txt" \
    "level_v2_cont 2903=$E/level_v2_cont_s2903.verified.txt" \
    "level_v2_guess 2911=$E/level_v2_guess_s2911.verified.txt" \
    "level_v2_guess 2912=$E/level_v2_guess_s2912.verified.txt" \
    "level_v2_guess 2913=$E/level_v2_guess_s2913.verified.txt" \
    "level_v2_guess 2914=$E/level_v2_guess_s2914.verified.txt" \
    "tracking from the shipped gait (track_angles 3001)=$T/track_angles_s3001.txt" \
    "tracking from the guess (track_angles_guess 3011)=$T/track_angles_guess_s3011.txt" \
    "tracking angles, moments and GRF from the guess (track_all_guess 3012)=$T/track_all_guess_s3012.txt" \
    "paper's objective from it, 2921=$E/level_v2_track_s2921.verified.txt" \
    "paper's objective from it, 2922=$E/level_v2_track_s2922.verified.txt" \
    "paper's objective from it, 2923=$E/level_v2_track_s2923.verified.txt" \
    "paper's objective from track_all, 2924=$E/level_v2_trackall_s2924.verified.txt" \
    "paper's objective from track_all, 2925=$E/level_v2_trackall_s2925.verified.txt" \
    "paper's objective from track_all, 2926=$E/level_v2_trackall_s2926.verified.txt" > "$tmp/table"
sh examples/basins_terms.sh "$build" "shipped (2904)=$E/level_v2_cont_s2904.verified.txt" \
    "tracked (3011)=$T/track_angles_guess_s3011.txt" > "$tmp/terms-tracked"
sh examples/basins_terms.sh "$build" "shipped (2904)=$E/level_v2_cont_s2904.verified.txt" \
    "from tracking (2921)=$E/level_v2_track_s2921.verified.txt" > "$tmp/terms-2921"
awk -v dir="$tmp" '
    /^<!-- gen:basins-[a-z0-9-]* -->$/ {
        print; name = $2; sub(/^gen:basins-/, "", name)
        f = dir "/" name
        while ((getline line < f) > 0) print line
        close(f); skip = 1; next }
    /^<!-- \/gen:basins-[a-z0-9-]* -->$/ { skip = 0 }
    !skip { print }' "$page" > "$tmp/page"
for b in table terms-tracked terms-2921; do
    grep -q "^<!-- gen:basins-$b -->\$" "$page" || { echo "basins_page: $page has no block basins-$b" >&2; exit 1; }
done
if [ "$check" = --check ]; then
    if cmp -s "$tmp/page" "$page"; then echo "basins-check: $page is up to date"
    else diff "$page" "$tmp/page" | head -20; echo "basins-check: FAIL: $page differs from make basins" >&2; exit 1; fi
else
    cp "$tmp/page" "$page"
fi
