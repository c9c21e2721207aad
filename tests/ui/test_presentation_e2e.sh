#!/bin/bash
# Presentation mode as a lecturer uses it, on a 1920x1080 screen under Xvfb: `view --present`
# fills the screen, its caption's text is at least twice as tall as in the normal mode (measured
# on screenshots: the height of the caption's first line of text), the speaker's notes are drawn,
# Esc (a clicker's "blank screen") neither quits nor leaves the mode, a clicker's PageDown with the
# decisions-only granularity passes over the bookkeeping, F1 shows the glossary, and P goes back
# to the window it was.
#
#   test_presentation_e2e.sh HULLSCOPE OUT_DIR
set -u
HS=$(realpath "$1")
OUT=$2
mkdir -p "$OUT"
OUT=$(realpath "$OUT")
E2E_SCREEN=1920x1080x24
# shellcheck source=e2e_common.sh
source "$(dirname "$0")/e2e_common.sh"

# LINE_HEIGHT SHOT X Y W H: the height in rows of the first run of rows, from the top of the
# region, that hold caption-bright pixels (the first line of text); the region must lie in the
# caption's dark panel, where only text is bright.
line_height() {
    convert "$OUT/$1.png" -crop "$4x$5+$2+$3" +repage -colorspace gray -threshold 80% -scale "1x$5!" -threshold 0 \
        -depth 8 gray:- | od -An -tu1 -v | tr -s ' ' '\n' | grep -v '^$' |
        awk 'BEGIN { h = 0; seen = 0 } { if ($1 > 0) { h++; seen = 1 } else if (seen) { exit } } END { print h }'
}
# NOTES_PIXELS SHOT: pixels in the speaker's notes' colour (rgb 255 226 150).
notes_pixels() {
    convert "$OUT/$1.png" -fuzz 6% -fill black +opaque 'rgb(255,226,150)' -fill white -opaque 'rgb(255,226,150)' \
        -format '%[fx:round(mean*w*h)]' info: 2>/dev/null
}
geometry() { xdotool getwindowgeometry --shell "$WID" | grep -E '^(WIDTH|HEIGHT)=' | cut -d= -f2 | paste -sd x; }

# The normal mode at the screen's size: the view right of the 340-pixel event list, under the
# menu bar; its caption's text starts 10 pixels in.
start_viewer normal --step 12 --size 1920x1080 --quit-after 60
if wait_window && wait_title 'demo - step 12/64 horizon'; then
    sleep 1
    shot normal
    eval "$(xdotool getwindowgeometry --shell "$WID")"
    normal_h=$(line_height normal $((X + 348)) $((Y + 28)) 160 120)
    normal_notes=$(notes_pixels normal)
    quit_viewer
else
    fail "no window in the normal mode"
fi
end_viewer normal

start_viewer present --present --step 12 --granularity decisions --quit-after 90
if wait_window && wait_title 'demo - step 12/64 horizon.*\[presenting\]'; then
    sleep 1.5
    g=$(geometry)
    [ "$g" = 1920x1080 ] && pass "--present fills the screen ($g)" || fail "--present: the window is $g, not 1920x1080"
    shot present
    eval "$(xdotool getwindowgeometry --shell "$WID")"
    present_h=$(line_height present $((X + 20)) $((Y + 16)) 400 300)
    if count_is "${normal_h:-x}" -gt 5 && count_is "${present_h:-x}" -ge $((2 * normal_h)); then
        pass "the caption's text is $present_h rows tall presenting, $normal_h in the normal mode (at least 2x)"
    else
        fail "the caption's first line: ${present_h:-?} rows presenting, ${normal_h:-?} normally (wanted at least 2x)"
    fi
    n=$(notes_pixels present)
    count_is "$n" -gt 300 && count_is "${normal_notes:-x}" -lt 20 &&
        pass "the speaker's notes are drawn presenting ($n pixels), not in the normal mode (${normal_notes})" ||
        fail "the notes' pixels: ${n:-?} presenting, ${normal_notes:-?} normally"

    press Escape
    sleep 1
    wait_window && title | grep -q '\[presenting\]' && pass "Esc neither quits nor leaves presentation mode" ||
        fail "after Esc the window is '$(title 2>/dev/null)'"

    press Next
    wait_title 'step 19/64 extreme_point' &&
        pass "decisions: the clicker's PageDown passes over the bookkeeping, from the horizon (12) to the next extreme point (19)" ||
        fail "decisions: after PageDown the title is '$(title)'"
    press Prior
    wait_title 'step 12/64 horizon' && pass "PageUp goes back to the horizon" || fail "after PageUp the title is '$(title)'"

    shot before_glossary
    press F1
    shot glossary
    d=$(pixels_differ before_glossary glossary '900x500+510+290')
    count_is "$d" -gt 20000 && pass "F1 shows the glossary ($d pixels of the screen's middle change)" ||
        fail "F1: ${d:-?} pixels of the screen's middle changed"
    press Escape

    press p
    # The title names the step before and after: wait for the mode's mark to go.
    for _ in $(seq 1 100); do title | grep -q '\[presenting\]' || break; sleep 0.1; done
    wait_title 'step 12/64 horizon' && ! title | grep -q '\[presenting\]' && sleep 1 && [ "$(geometry)" = 1400x860 ] &&
        pass "P leaves presentation mode, back to the 1400x860 window" ||
        fail "after P: '$(title)', $(geometry)"
    quit_viewer
else
    fail "no window presenting"
fi
end_viewer present

# The 2-D lecture: presenting from step 0, by decisions, its title the lecture's.
start_viewer lecture --lecture 2d --quit-after 60
if wait_window && wait_title 'QuickHull in 2-D.* - step 0/[0-9]+.*\[presenting\]'; then
    pass "--lecture 2d opens presenting at step 0 ($(title))"
    press Next
    wait_title 'step 2/[0-9]+ simplex_search' && pass "the lecture's first PageDown is the simplex search" ||
        fail "the lecture after PageDown: '$(title)'"
    # A 2-D input's run searches twice (first as 3-D, finding it flat): on to the first EP,
    # stopping at decisions only.
    stops=
    for _ in 1 2 3; do
        press Next
        sleep 0.6
        stops="$stops $(title | grep -Eo 'step [0-9]+/[0-9]+ [a-z_]+' | awk '{ print $3 }')"
        title | grep -q 'extreme_point' && break
    done
    if title | grep -q 'extreme_point' && ! echo "$stops" | grep -Eq 'faces_|points_|stage|dimension'; then
        pass "then on by decisions to its first extreme point:$stops"
    else
        fail "the lecture's PageDowns stopped at:$stops"
    fi
    quit_viewer
else
    fail "no lecture window ($(title 2>/dev/null))"
fi
end_viewer lecture

finish presentation
