#!/bin/bash
# The viewer as a person uses it: a real window under Xvfb, keys and mouse drags sent with
# xdotool, screenshots taken with ImageMagick's import and compared with its compare. Checks that
# stepping changes the view and the step shown (the window's title names the step), that play
# stops at a breakpoint, that a drag turns the view, the wheel zooms it and a right drag pans it,
# that a click in the view fills the inspector and F focuses on it, that a cube scaled by 2^63 is
# the cube's picture, that a bad file shows its error on screen
# while the run shown stays, and that a bad file on the command line leaves its message in the
# window and exits 3 when closed; that Ctrl+S and Ctrl+E save a trace and a hull that check and
# validate pass; that "Reduce this input" opens the reduced points; that two runs compared side
# by side stop together where they part, marked in both; that edit mode adds a point by a click,
# moves one by a drag and removes one by Delete, each changing the picture, and that stepping
# back gives the picture before the edits again; that the edited points save, a bad merge says
# why, and a fracture and a plane cut draw their pieces.
#
#   test_viewer_e2e.sh HULLSCOPE OUT_DIR
#
# Needs xvfb-run, xdotool and ImageMagick (.ci/install-deps installs them). Screenshots and the
# viewer's log are left in OUT_DIR.
set -u
HS=$(realpath "$1")
OUT=$2
mkdir -p "$OUT"
OUT=$(realpath "$OUT")
E2E_SCREEN=1400x860x24
# shellcheck source=e2e_common.sh
source "$(dirname "$0")/e2e_common.sh"

# A good file and a bad one for the open dialog.
printf '3\n8\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n' >"$OUT/cube8.txt"
printf '3\n5\n0 0 0\n1 0 0\nnot a number\n' >"$OUT/bad.txt"

env "${VIEW_ENV[@]}" "$HS" view --step 12 --break merge --stats "$OUT/stats.json" >"$OUT/viewer.out" 2>"$OUT/viewer.err" &
VIEWER=$!
trap cleanup EXIT

wait_window || { echo "FAIL: no viewer window appeared"; cat "$OUT/viewer.err"; exit 1; }
xdotool windowfocus --sync "$WID" 2>/dev/null || true

# Pixels of the 3-D view (the window's middle, between the panels) that differ by more than 8%
# in colour between two screenshots; the panels' text (frame times) is left out.
VIEW_REGION='660x700+345+30'
differ() { pixels_differ "$1" "$2" "$VIEW_REGION"; }
# Pixels of a screenshot's region in the viewer's error colour (ImGui text, rgb 255 107 107).
red_pixels() {
    convert "$OUT/$1.png[$2]" -fuzz 12% -fill black +opaque 'rgb(255,107,107)' -fill white -opaque 'rgb(255,107,107)' \
        -format '%[fx:round(mean*w*h)]' info: 2>/dev/null
}
STATUS_REGION='1400x26+0+834'

wait_title 'demo - step 12/64 horizon' && pass "opens the demo at step 12, the first horizon" ||
    fail "the title is '$(title)', not the demo at step 12"
shot step8

key Right
wait_title 'step 13/64 faces_deleted' && pass "Right steps on to step 13 (faces_deleted)" || fail "after Right the title is '$(title)'"
shot step9
d=$(differ step8 step9)
count_is "$d" -gt 500 && pass "stepping changes the view ($d pixels differ)" || fail "step 8 and 9 look the same ($d pixels differ)"

key Left
wait_title 'step 12/64 horizon' && pass "Left steps back to step 12" || fail "after Left the title is '$(title)'"
shot step8b
d=$(differ step8 step8b)
count_is "$d" -lt 200 && pass "stepping back gives step 8's picture again ($d pixels differ)" ||
    fail "step 8 drawn again differs in $d pixels"

# Saving: Ctrl+S the run as a trace, Ctrl+E the hull at this step, each where the dialog is told.
save_as() {  # KEY PATH: opens the save dialog, replaces the offered name with PATH, saves
    key "$1"
    sleep 0.6
    press ctrl+a
    xdotool type --delay 15 "$2"
    press Return
    for _ in $(seq 1 50); do [ -s "$2" ] && return 0; sleep 0.1; done
    return 1
}
if save_as ctrl+s "$OUT/saved.trace"; then
    n=$("$HS" events "$OUT/saved.trace" 2>/dev/null | grep -c '"type"')
    "$HS" check "$OUT/saved.trace" >/dev/null 2>&1 && [ "$n" -eq 64 ] &&
        pass "Ctrl+S saves the run as a trace: $n events, and check passes it" ||
        fail "the saved trace has $n events or fails check"
else
    fail "Ctrl+S wrote no trace"
fi
if save_as ctrl+e "$OUT/step12.off"; then
    "$HS" validate "$OUT/step12.off" >"$OUT/validate.out" 2>&1 &&
        pass "Ctrl+E saves the hull at step 12, and validate passes it: $(head -c 120 "$OUT/validate.out")" ||
        fail "the hull saved at step 12 fails validate: $(head -c 300 "$OUT/validate.out")"
else
    fail "Ctrl+E wrote no hull"
fi
title | grep -q 'step 12/64 horizon' && pass "saving leaves the step where it was" || fail "after saving the title is '$(title)'"

key Up
wait_title 'step 18/64 stage \(iteration 2\)' && pass "Up jumps to the next iteration (step 18)" || fail "after Up the title is '$(title)'"
key Down
wait_title 'step 9/64 stage \(iteration 1\)' && pass "Down jumps back to the previous iteration start (step 9)" ||
    fail "after Down the title is '$(title)'"
key Next
wait_title 'step 10/64' && pass "PageDown steps on (a presenter's clicker)" || fail "after PageDown the title is '$(title)'"
key Prior
wait_title 'step 9/64' && pass "PageUp steps back" || fail "after PageUp the title is '$(title)'"
key End
wait_title 'step 64/64 done' && pass "End goes to the last step" || fail "after End the title is '$(title)'"
key Home
wait_title 'step 0/64' && pass "Home goes to step 0" || fail "after Home the title is '$(title)'"

# Play from the start stops at the first merge (--break merge), step 25.
key space
wait_title 'step 25/64 merge \(coplanar\)$' && pass "play stops at the merge breakpoint (step 25)" ||
    fail "after play the title is '$(title)', not stopped at step 25"
sleep 1
title | grep -q 'step 25/64 merge (coplanar)$' && pass "and stays there, paused" || fail "play went on: '$(title)'"
shot merge16

# A drag in the view orbits the camera: the picture changes, the step does not.
eval "$(xdotool getwindowgeometry --shell "$WID")"
cx=$((X + 680)); cy=$((Y + 380))
# As a hand drags: a few moves a frame or more apart (a slow software frame is ~50 ms).
xdotool mousemove $cx $cy sleep 0.3 mousedown 1 sleep 0.3
for i in 1 2 3 4 5 6; do xdotool mousemove $((cx + 20 * i)) $((cy + 5 * i)) sleep 0.15; done
xdotool mouseup 1
shot orbit
d=$(differ merge16 orbit)
count_is "$d" -gt 2000 && pass "a left drag orbits the view ($d pixels differ)" || fail "the drag changed $d pixels only"
title | grep -q 'step 25/64' && pass "the drag leaves the step" || fail "the drag moved the step: '$(title)'"

# The wheel zooms; a right drag pans.
xdotool mousemove $cx $cy sleep 0.2 click 4 sleep 0.1 click 4 sleep 0.1 click 4
shot zoom
d=$(differ orbit zoom)
count_is "$d" -gt 2000 && pass "the wheel zooms the view ($d pixels differ)" || fail "the wheel changed $d pixels only"
xdotool mousemove $cx $cy sleep 0.3 mousedown 3 sleep 0.3
for i in 1 2 3 4 5 6; do xdotool mousemove $((cx - 15 * i)) $((cy + 10 * i)) sleep 0.15; done
xdotool mouseup 3
shot pan
d=$(differ zoom pan)
count_is "$d" -gt 2000 && pass "a right drag pans the view ($d pixels differ)" || fail "the right drag changed $d pixels only"

# A click in the view picks what is under it, and the inspector (the right panel) shows it.
SIDE_REGION='370x500+1025+200'
# Pressed and released a frame or more apart: ImGui 1.86 reads the mouse once a frame.
xdotool mousemove $cx $cy sleep 0.3 mousedown 1 sleep 0.15 mouseup 1
shot picked
d=$(pixels_differ pan picked "$SIDE_REGION")
count_is "$d" -gt 500 && pass "a click in the view fills the inspector ($d pixels of the panel differ)" ||
    fail "a click in the view changed $d pixels of the inspector"
# F moves the view's target to what was picked: the picture moves.
key f
shot focused
d=$(differ picked focused)
[ "${d:-0}" -gt 500 ] && pass "F focuses on the selection ($d pixels differ)" || fail "F changed $d pixels only"

# A bad file: its error is shown, the run stays.
key ctrl+o
sleep 0.5
xdotool type --delay 20 "$OUT/bad.txt"
press Return
wait_title 'demo - step 25/64 merge \(coplanar\) \[error\]' && pass "a bad file shows an error and the demo stays" ||
    fail "after opening bad.txt the title is '$(title)'"
grep -q "could not open bad.txt: .*bad.txt" "$OUT/viewer.err" && pass "the reader's message: $(grep 'could not open' "$OUT/viewer.err")" ||
    fail "no reader's message on standard error"
shot bad_file
r0=$(red_pixels orbit "$STATUS_REGION"); r1=$(red_pixels bad_file "$STATUS_REGION")
count_is "$r0" -ge 0 && count_is "$r1" -gt $((r0 + 200)) && pass "the error is on screen, in red in the status bar ($r1 pixels, $r0 before)" ||
    fail "the status bar shows no error: $r1 red pixels, $r0 before"

# A good file opens.
key ctrl+o
sleep 0.5
xdotool type --delay 20 "$OUT/cube8.txt"
press Return
wait_title 'cube8.txt - step [0-9]+/[0-9]+' && pass "Ctrl+O opens cube8.txt" || fail "after opening cube8.txt the title is '$(title)'"
shot cube8

# A presenter's clicker sends Esc: it never quits. Ctrl+Q asks, with a run shown; Enter quits.
key Escape
sleep 1
kill -0 $VIEWER 2>/dev/null && pass "Esc does not quit" || fail "Esc closed the window"
key ctrl+q
sleep 1
kill -0 $VIEWER 2>/dev/null && pass "Ctrl+Q with a run shown asks first" || fail "Ctrl+Q quit without asking"
key Return
for _ in $(seq 1 50); do kill -0 $VIEWER 2>/dev/null || break; sleep 0.1; done
if kill -0 $VIEWER 2>/dev/null; then
    fail "Ctrl+Q, Enter did not close the window"
else
    wait $VIEWER
    rc=$?
    [ $rc -eq 0 ] && pass "Ctrl+Q, Enter closes the window, exit 0" || fail "the viewer exited with $rc"
fi
[ -s "$OUT/stats.json" ] && pass "frame statistics written: $(tr -d '\n ' <"$OUT/stats.json" | cut -c1-200)" ||
    fail "no --stats file"
# Under Xvfb the window's GL is llvmpipe: the still view is single-sampled by default.
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); sys.exit(not ("llvmpipe" in j["renderer"] and j["still_samples"] == 0))' \
    "$OUT/stats.json" 2>/dev/null && pass "llvmpipe: the still view single-sampled" ||
    fail "expected still_samples 0 on llvmpipe in $OUT/stats.json"
trap - EXIT

# A bad file asked for on the command line: the window says why and stays until closed, and the
# exit code says no run was shown.
env "${VIEW_ENV[@]}" "$HS" view "$OUT/bad.txt" --quit-after 5 >"$OUT/viewer_bad.out" 2>"$OUT/viewer_bad.err" &
VIEWER=$!
trap cleanup EXIT
if ! wait_window; then
    fail "no window for a bad file on the command line"
else
    wait_title '\[error\]' && pass "a bad file on the command line: the title says [error]" ||
        fail "with a bad file on the command line the title is '$(title)'"
    shot bad_first
    # The timeline's place, under the view: the message, kept.
    r=$(red_pixels bad_first '680x90+340+742')
    count_is "$r" -gt 200 && pass "its message is shown where the timeline would be ($r red pixels)" ||
        fail "no error message in the timeline's place ($r red pixels)"
fi
wait $VIEWER
rc=$?
[ $rc -eq 3 ] && pass "closed without a run: exit 3" || fail "with a bad file on the command line the viewer exited with $rc"
grep -q "could not open bad.txt" "$OUT/viewer_bad.err" && pass "and said why on standard error" ||
    fail "no message on standard error: $(cat "$OUT/viewer_bad.err")"
trap - EXIT

# A cube scaled by 2^63 (9.2e18; 5e18 and more crashed the viewer) is the picture of the cube
# itself, but for the tolerance in the caption.
"$HS" gen cube --n 300 --seed 3 --out "$OUT/c300.txt" >/dev/null 2>&1
python3 -c 'import sys; l = open(sys.argv[1]).read().split("\n")
print(l[0]); print(l[1]); [print(" ".join(repr(float(v) * 2.0 ** 63) for v in x.split())) for x in l[2:] if x.strip()]' \
    "$OUT/c300.txt" >"$OUT/c300_2e63.txt"
for f in c300 c300_2e63; do
    env "${VIEW_ENV[@]}" "$HS" view "$OUT/$f.txt" --quit-after 6 >"$OUT/viewer_$f.out" 2>"$OUT/viewer_$f.err" &
    VIEWER=$!
    trap cleanup EXIT
    if wait_window && wait_title "$f.txt - step"; then
        sleep 2.5
        shot "view_$f"
    else
        fail "no window for $f.txt"
    fi
    wait $VIEWER
    rc=$?
    [ $rc -eq 0 ] && pass "view $f.txt: exit 0" || fail "view $f.txt exited with $rc: $(head -c 300 "$OUT/viewer_$f.err")"
    trap - EXIT
done
BELOW_CAPTION='660x620+345+110'  # the view less the caption's lines (the name, the tolerance)
d=$(compare -metric AE -fuzz 8% "$OUT/view_c300.png[$BELOW_CAPTION]" "$OUT/view_c300_2e63.png[$BELOW_CAPTION]" null: 2>&1 | cut -d' ' -f1)
[ -n "$d" ] && [ "$d" -lt 100 ] && pass "the cube scaled by 2^63 is the cube's picture ($d pixels differ)" ||
    fail "the cube scaled by 2^63 differs from the cube in ${d:-?} pixels"


# The clicker at the lecture's pace (--granularity decisions): PageDown passes over the
# bookkeeping (faces deleted and made, points moved, the next stage) to the next decision, and
# still steps while a text field (the event list's search) has the keyboard.
start_viewer clicker --step 12 --granularity decisions --quit-after 30
if wait_window && wait_title 'demo - step 12/64 horizon'; then
    xdotool windowfocus --sync "$WID" 2>/dev/null || true
    key Next
    wait_title 'step 19/64 extreme_point' && pass "decisions: PageDown from the horizon (12) to the next extreme point (19)" ||
        fail "decisions: after PageDown the title is '$(title)'"
    click_at 170 60  # the event list's search field
    key Next
    wait_title 'step 20/64 visible_faces' && pass "PageDown steps while a text field has the keyboard" ||
        fail "PageDown in a text field: the title is '$(title)'"
    key Prior
    wait_title 'step 19/64 extreme_point' && pass "PageUp too" || fail "PageUp in a text field: the title is '$(title)'"
    quit_viewer
else
    fail "no window for the clicker"
fi
end_viewer clicker

# Pictures out (the Display tab): a screenshot at render's size, and steps 12 to 64 (the range
# it offers from the step shown) as an animated GIF, each to the file the save dialog is told.
save_by_click() {  # X Y PATH SECONDS: the button at X Y opens the save dialog; waits for PATH
    click_at "$1" "$2"
    sleep 0.6
    press ctrl+a
    xdotool type --delay 15 "$3"
    press Return
    for _ in $(seq 1 $(($4 * 10))); do [ -s "$3" ] && return 0; sleep 0.1; done
    return 1
}
start_viewer export --step 12 --quit-after 90
if wait_window && wait_title 'demo - step 12/64 horizon'; then
    xdotool windowfocus --sync "$WID" 2>/dev/null || true
    click_at 1243 39  # the Display tab
    sleep 0.5
    if save_by_click 1208 522 "$OUT/picture.png" 10; then
        size=$(identify -format '%wx%h' "$OUT/picture.png" 2>/dev/null)
        [ "$size" = 1280x720 ] && pass "the screenshot button writes the chosen file at 1280x720" ||
            fail "the screenshot is '$size'"
    else
        fail "the screenshot button wrote no file"
    fi
    if save_by_click 1208 572 "$OUT/steps.gif" 60; then
        frames=$(identify -format '%wx%h\n' "$OUT/steps.gif" 2>/dev/null | sort | uniq -c | tr -s ' ')
        [ "$frames" = " 53 1280x720" ] && pass "the animation button writes steps 12 to 64, 53 frames of 1280x720" ||
            fail "the animation's frames: '$frames'"
        title | grep -q 'step 12/64 horizon' && pass "and the view stands where it stood" || fail "after the animation the title is '$(title)'"
    else
        fail "the animation button wrote no file"
    fi
    quit_viewer
else
    fail "no window for the exports"
fi
end_viewer export

# Two runs side by side (view --compare): a thin shell, and its trace with a tolerance that
# merges. Play stops where `hullscope diff` says they part, both views stand there, and the
# differing elements are marked in magenta in both.
"$HS" gen shell -n 400 --width 1e-7 --seed 3 --out "$OUT/shell.txt" >/dev/null 2>&1
"$HS" trace "$OUT/shell.txt" --eps 1e-4 --out "$OUT/shell_eps.trace" >/dev/null 2>&1
part=$("$HS" diff "$OUT/shell.txt" "$OUT/shell_eps.trace" --json 2>/dev/null |
    python3 -c 'import json,sys; d=json.load(sys.stdin)["divergence"]; print(d["step_a"], d["step_b"])')
read -r part_a part_b <<<"$part"
magenta() {  # SHOT REGION: pixels of the divergence marks' colour (rgb 255 64 220)
    convert "$OUT/$1.png[$2]" -fuzz 10% -fill black +opaque 'rgb(255,64,220)' -fill white -opaque 'rgb(255,64,220)' \
        -format '%[fx:round(mean*w*h)]' info: 2>/dev/null
}
start_viewer compare "$OUT/shell.txt" --compare "$OUT/shell_eps.trace" --speed 2000 --quit-after 40
if [ -n "$part_a" ] && wait_window && wait_title 'shell.txt - step .* \| vs shell_eps.trace step'; then
    pass "view --compare: both runs open, the title names the other and its step"
    xdotool windowfocus --sync "$WID" 2>/dev/null || true
    key Home
    key space
    wait_title "step $part_a/[0-9]+ .*\| vs shell_eps.trace step $part_b\$" &&
        pass "play stops where diff says the runs part (step $part_a, the other at $part_b)" ||
        fail "play did not stop at step $part_a: the title is '$(title)'"
    shot compare
    left=$(magenta compare '330x700+345+30')
    right=$(magenta compare '330x700+684+30')
    count_is "$left" -gt 20 && count_is "$right" -gt 20 &&
        pass "what differs is marked in both views ($left and $right pixels)" ||
        fail "the divergence marks: $left pixels on the left, $right on the right"
    quit_viewer
else
    fail "no compared window (diff said '$part'): $(head -c 300 "$OUT/viewer_compare.err")"
fi
end_viewer compare

# "Reduce this input" (the Run tab): the fuzzer's open case shrunk in the background to the six
# points `hullscope reduce` finds, and opened in its place.
NEEDLE=$(realpath "$(dirname "$0")/../data/open/needle_duplicates_1e17.txt")
start_viewer reduce "$NEEDLE" --quit-after 40
if wait_window && wait_title 'needle_duplicates_1e17.txt - step'; then
    xdotool windowfocus --sync "$WID" 2>/dev/null || true
    click_at 1194 39  # the Run tab
    sleep 0.5
    click_at 1208 696  # its "reduce" button, where the tab lays it out for this run at this size
    wait_title 'reduced needle_duplicates_1e17.txt \(6 of 71 points\)' &&
        pass "Reduce this input opens the 6 points that still fail" ||
        fail "after reduce the title is '$(title)'"
    shot reduced
    quit_viewer
else
    fail "no window for the needle case"
fi
end_viewer reduce

# Edit mode (E): a click adds a point, a drag moves one, Delete removes the selected one, each
# a new stretch of steps at the end of the timeline; Ctrl+Z steps back over an edit, and the
# picture before the edits comes back; Ctrl+Y steps on again. The edited points are saved; a
# bad file to merge says why; a Voronoi fracture and a plane dragged across cut the hull into
# pieces drawn apart, a piece chosen shown in the inspector. The pictures are compared below
# the caption (its "step N / M" counts the longer timeline) and beside the tool window (its
# counts change), on the left of the view.
EDIT_REGION='350x460+345+275'
# The step and the last step in the title.
step_of() { title | sed -nE 's/.* - step ([0-9]+)\/([0-9]+).*/\1/p'; }
last_of() { title | sed -nE 's/.* - step ([0-9]+)\/([0-9]+).*/\2/p'; }
# Waits up to 10 s for an edit: a timeline longer than $1, standing at its end.
wait_edit() {
    for _ in $(seq 1 100); do
        local k n
        k=$(step_of); n=$(last_of)
        [ -n "$n" ] && [ "$n" -gt "$1" ] && [ "$k" = "$n" ] && return 0
        sleep 0.1
    done
    return 1
}
wait_step() {  # STEP: up to 10 s for the title to stand at it
    for _ in $(seq 1 100); do [ "$(step_of)" = "$1" ] && return 0; sleep 0.1; done
    return 1
}
edit_differ() { pixels_differ "$1" "$2" "$EDIT_REGION"; }
"$HS" gen cube --n 30 --seed 4 --out "$OUT/merge30.txt" >/dev/null 2>&1
start_viewer edit --quit-after 120
if wait_window && wait_title 'demo - step 12/64 horizon'; then
    xdotool windowfocus --sync "$WID" 2>/dev/null || true
    key e
    wait_title 'demo - step 63/63 stage \(finish\)' && pass "E: edit mode, the timeline the editable hull's build (63 steps)" ||
        fail "after E the title is '$(title)'"
    end0=$(last_of)
    shot edit0
    # A click in the middle of the view: a point just outside the face under the cursor.
    click_at 680 380
    wait_edit "$end0" && pass "a click adds a point: the timeline grows to $(last_of) steps, standing at its end" ||
        fail "after the click the title is '$(title)'"
    end1=$(last_of)
    shot edit1
    d=$(edit_differ edit0 edit1)
    count_is "$d" -gt 500 && pass "the added point changes the picture ($d pixels differ)" || fail "the add changed $d pixels only"
    # A drag of that point (it lies under the cursor): moved, one edit on release.
    eval "$(xdotool getwindowgeometry --shell "$WID")"
    xdotool mousemove $((X + 680)) $((Y + 380)) sleep 0.3 mousedown 1 sleep 0.3
    for i in 1 2 3 4 5 6; do xdotool mousemove $((X + 680 - 15 * i)) $((Y + 380 + 12 * i)) sleep 0.15; done
    xdotool mouseup 1
    wait_edit "$end1" && pass "a drag moves the point: the timeline grows to $(last_of) steps" ||
        fail "after the drag the title is '$(title)'"
    end2=$(last_of)
    shot edit2
    d=$(edit_differ edit1 edit2)
    count_is "$d" -gt 500 && pass "the move changes the picture ($d pixels differ)" || fail "the move changed $d pixels only"
    # Delete: the moved point (selected) removed.
    press Delete
    wait_edit "$end2" && pass "Delete removes the selected point: the timeline grows to $(last_of) steps" ||
        fail "after Delete the title is '$(title)'"
    end3=$(last_of)
    shot edit3
    d=$(edit_differ edit2 edit3)
    count_is "$d" -gt 200 && pass "the removal changes the picture ($d pixels differ)" || fail "the removal changed $d pixels only"
    # Stepping back over the edits: the removal undone, then the move, then the add.
    key ctrl+z
    wait_step "$end2" && pass "Ctrl+Z steps back to the end of the move (step $end2)" || fail "after Ctrl+Z the title is '$(title)'"
    shot undo1
    d=$(edit_differ edit3 undo1)
    count_is "$d" -gt 200 && pass "the removed point is back ($d pixels differ from after the removal)" ||
        fail "stepping back over the removal changed $d pixels only"
    key ctrl+z
    wait_step "$end1" || fail "after the second Ctrl+Z the title is '$(title)'"
    key ctrl+z
    wait_step "$end0" && pass "Ctrl+Z twice more: step $end0, before the add" || fail "after three Ctrl+Z the title is '$(title)'"
    shot undo3
    # The same state from the same camera is drawn again exactly (0 pixels differ); the added
    # point left drawn as a dot, had it stayed (a replay that knew no better), was 44.
    d=$(edit_differ edit0 undo3)
    count_is "$d" -lt 10 && pass "stepping back gives the picture before the edits again ($d pixels differ)" ||
        fail "stepped back before the edits, the picture differs in $d pixels"
    key ctrl+y
    wait_step "$end1" && pass "Ctrl+Y steps on over the add (step $end1)" || fail "after Ctrl+Y the title is '$(title)'"
    shot redo1
    d=$(edit_differ undo3 redo1)
    count_is "$d" -gt 500 && pass "and the added point is drawn again ($d pixels differ)" || fail "Ctrl+Y changed $d pixels only"
    # The edited points, saved (the tool window's button): 189 of the demo, one added, moved and
    # removed, so 189 again; their hull is the demo's.
    click_at 915 188
    sleep 0.6
    press ctrl+a
    xdotool type --delay 15 "$OUT/edited.txt"
    press Return
    for _ in $(seq 1 50); do [ -s "$OUT/edited.txt" ] && break; sleep 0.1; done
    n=$(sed -n 2p "$OUT/edited.txt" 2>/dev/null)
    [ "$n" = 189 ] && pass "the edited points are saved: $n points" || fail "the saved points: '$n' (file $(ls -la "$OUT/edited.txt" 2>&1))"
    # A bad file to merge: the message line says why, the run stays.
    before=$(last_of)
    click_at 798 188
    sleep 0.6
    press ctrl+a
    xdotool type --delay 15 "$OUT/bad.txt"
    press Return
    wait_title '\[error\]' && pass "merging a bad file: the title says [error]" || fail "after merging bad.txt the title is '$(title)'"
    shot merge_bad
    r=$(red_pixels merge_bad "$STATUS_REGION")
    count_is "$r" -gt 200 && pass "its message is in the status bar, in red ($r pixels)" || fail "no red message: $r pixels"
    [ "$(last_of)" = "$before" ] && pass "and the timeline stays ($before steps)" || fail "the bad merge changed the title to '$(title)'"
    # A good one: 30 points more, one edit.
    click_at 798 188
    sleep 0.6
    press ctrl+a
    xdotool type --delay 15 "$OUT/merge30.txt"
    press Return
    wait_edit "$before" && pass "merging merge30.txt: a new stretch, $(last_of) steps" || fail "after the merge the title is '$(title)'"
    shot merged
    # A Voronoi fracture into 8 (the default): the pieces drawn apart.
    click_at 805 238
    sleep 1
    shot fractured
    d=$(pixels_differ merged fractured "$VIEW_REGION")
    count_is "$d" -gt 2000 && pass "Voronoi fracture: the pieces drawn apart ($d pixels differ)" || fail "the fracture changed $d pixels only"
    # The first piece in the list: its counts in the inspector.
    click_at 800 292
    sleep 0.8
    shot piece
    d=$(pixels_differ fractured piece "$SIDE_REGION")
    count_is "$d" -gt 300 && pass "a piece chosen: the inspector shows it ($d pixels of the panel differ)" ||
        fail "choosing a piece changed $d pixels of the inspector"
    # A click on another piece in the view (right of the middle) chooses it.
    click_at 940 520
    sleep 0.8
    shot piece_clicked
    d=$(pixels_differ piece piece_clicked '370x120+1025+30')  # the inspector's first lines: the piece
    count_is "$d" -gt 100 && pass "a click on another piece chooses it ($d pixels of the inspector differ)" ||
        fail "clicking a piece changed $d pixels of the inspector"
    # The plane tool: a drag down across the middle cuts the hull in two.
    click_at 835 106
    xdotool mousemove $((X + 520)) $((Y + 300)) sleep 0.3 mousedown 1 sleep 0.3
    for i in 1 2 3 4 5 6; do xdotool mousemove $((X + 520 + 5 * i)) $((Y + 300 + 30 * i)) sleep 0.15; done
    xdotool mouseup 1
    sleep 1
    shot split
    d=$(pixels_differ piece split "$VIEW_REGION")
    count_is "$d" -gt 2000 && pass "a plane dragged across: the two pieces drawn apart ($d pixels differ)" ||
        fail "the plane's drag changed $d pixels only"
    quit_viewer
else
    fail "no window for edit mode"
fi
end_viewer edit

if [ $failures -gt 0 ]; then
    echo "$failures check(s) failed; screenshots and the viewer's log are in $OUT"
    cat "$OUT/viewer.err"
    exit 1
fi
echo "all viewer checks passed"
