#!/bin/sh
# check_svg_render.sh BUILD - the animated SVG of `gait simulate --svg` renders
# in a real browser: headless Chromium screenshots a loaded, inclined walk at
# two paused animation times, which must be non-empty images that differ (the
# figure moves). With rsvg-convert, a static frame (--svg-frame) is rendered
# too. Skipped when neither tool is installed. Run by `make check`.
set -u
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
browser=""
for b in chromium chromium-browser google-chrome; do
    command -v "$b" >/dev/null 2>&1 && { browser=$b; break; }
done
if [ -z "$browser" ] && ! command -v rsvg-convert >/dev/null 2>&1; then
    echo "check_svg_render: no chromium and no rsvg-convert, skipped"
    exit 0
fi
"$build/gait" simulate --quiet --load 8 --incline 3 --duration 2 --svg "$tmp/walk.svg" || [ $? -eq 1 ] || exit 1
fail=0
# A browser that cannot start (it happens under heavy load) is retried, then
# skipped: a missing screenshot says nothing about the SVG, which would still
# give an image (a blank one) if it were broken.
shot() { # shot T: screenshot of the animation paused at T s, into frameT.png
    { echo '<!doctype html><html><body style="margin:0">'; cat "$tmp/walk.svg"
      echo "<script>var s = document.querySelector('svg'); s.pauseAnimations(); s.setCurrentTime($1);</script>"
      echo '</body></html>'; } >"$tmp/frame.html"
    for try in 1 2 3; do
        rm -f "$tmp/frame$1.png"
        timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars \
            --window-size=640,360 --screenshot="$tmp/frame$1.png" "file://$tmp/frame.html" \
            >"$tmp/log" 2>&1
        [ -s "$tmp/frame$1.png" ] && return 0
        sleep 2
    done
    return 1
}
if [ -n "$browser" ]; then
    if shot 0.2 && shot 1.3; then
        for t in 0.2 1.3; do
            if [ "$(wc -c <"$tmp/frame$t.png")" -lt 5000 ]; then
                echo "FAIL check_svg_render: $browser rendered an empty image at t = $t"
                fail=1
            fi
        done
        if cmp -s "$tmp/frame0.2.png" "$tmp/frame1.3.png"; then
            echo "FAIL check_svg_render: frames at 0.2 s and 1.3 s are identical (no animation)"
            fail=1
        fi
        [ "$fail" -eq 0 ] && echo "check_svg_render: $browser rendered two different frames"
    else
        echo "check_svg_render: $browser did not start (3 tries), browser check skipped"
        tail -3 "$tmp/log"
    fi
fi
if command -v rsvg-convert >/dev/null 2>&1; then
    "$build/gait" simulate --quiet --duration 1 --svg-frame 10 --svg "$tmp/static.svg" &&
        rsvg-convert -o "$tmp/static.png" "$tmp/static.svg" && [ -s "$tmp/static.png" ] &&
        echo "check_svg_render: rsvg-convert rendered a static frame" ||
        { echo "FAIL check_svg_render: rsvg-convert"; fail=1; }
fi
exit $fail
