# What the viewer's end-to-end scripts share, sourced after they set HS (the hullscope binary),
# OUT (the folder for screenshots and logs) and E2E_SCREEN (the virtual screen, WxHxD): the
# virtual X server, checks and their count, and the ways a person drives the window (keys held
# across frames, clicks in steps, starting and closing a viewer).

for tool in xvfb-run xdotool import compare convert; do
    command -v $tool >/dev/null || { echo "FAIL: $tool is not installed (.ci/install-deps installs it)"; exit 1; }
done

if [ -z "${HULLSCOPE_E2E_INNER:-}" ]; then
    # Re-run the script inside a virtual X server of a fixed size. -noreset: Xvfb otherwise
    # resets when its last client goes, and a viewer started in that moment finds no display
    # (it happened once in CI, after Escape closed the window).
    HULLSCOPE_E2E_INNER=1 exec xvfb-run -a -s "-screen 0 $E2E_SCREEN -nolisten tcp -noreset" "$0" "$@"
fi

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# The window process's environment (env arguments before "$HS").
VIEW_ENV=()
if [ -n "${HULLSCOPE_SANITIZED:-}" ]; then
    # Mesa's DRI driver, unloaded when the display closes at exit, leaves its globals' memory
    # behind, unreachable once it is gone (240 bytes in 3 blocks, of a module LeakSanitizer can no
    # longer name). Loaded from the start (after ASan's runtime, which must come first), it stays,
    # its memory stays reachable, and leaks are checked in the window process like everywhere.
    asan=$(ldd "$HS" | awk '/libasan/ { print $3 }')
    driver=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
    if [ -e "$asan" ] && [ -e "$driver" ]; then
        VIEW_ENV=("LD_PRELOAD=$asan:$driver")
    else
        VIEW_ENV=("ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0")
        echo "note: leak detection off for the window process (no $driver to keep loaded)"
    fi
fi

VIEWER=
cleanup() { [ -n "$VIEWER" ] && kill $VIEWER 2>/dev/null; wait $VIEWER 2>/dev/null; }

# Sets WID to the viewer's window, waiting up to 10 s for it; fails if none appears.
wait_window() {
    WID=
    for _ in $(seq 1 100); do
        WID=$(xdotool search --name '^hullscope' 2>/dev/null | head -1)
        [ -n "$WID" ] && return 0
        sleep 0.1
    done
    return 1
}
title() { xdotool getwindowname "$WID"; }
# Waits up to 10 s for the title to match an extended regular expression.
wait_title() {
    for _ in $(seq 1 100); do
        title | grep -Eq "$1" && return 0
        sleep 0.1
    done
    return 1
}
shot() { sleep 0.4; import -window root "$OUT/$1.png"; }
# compare's count of differing pixels in REGION, as a whole number; anything else (a missing
# screenshot, an error from compare) prints "none", which every -lt and -gt test below fails on.
pixels_differ() {
    local n
    n=$(compare -metric AE -fuzz 8% "$OUT/$1.png[$3]" "$OUT/$2.png[$3]" null: 2>&1 | cut -d' ' -f1)
    if [[ "$n" =~ ^[0-9]+(\.[0-9]+)?(e\+?[0-9]+)?$ ]]; then printf '%.0f\n' "$n"; else echo none; fi
}
# COUNT OP LIMIT: a numeric test that fails, rather than errs, when COUNT is not a number.
count_is() { [[ "$1" =~ ^[0-9]+$ ]] && [ "$1" "$2" "$3" ]; }
key() { xdotool key --clearmodifiers "$@"; }
# A key held across frames: ImGui 1.86 reads the keys once a frame, so a press and a release in
# one frame (a slow one, under the sanitizers) would be lost to a text field.
press() { xdotool keydown --clearmodifiers "$1" sleep 0.25 keyup "$1"; }
# A click at window coordinates X Y, in steps ImGui 1.86 sees apart: it reads the mouse once a
# frame, so a move, a press and a release in one frame would be no click on the place moved to.
click_at() {
    eval "$(xdotool getwindowgeometry --shell "$WID")"
    xdotool mousemove $((X + $1)) $((Y + $2)) sleep 0.3 mousedown 1 sleep 0.15 mouseup 1 sleep 0.2
}

quit_viewer() { key ctrl+q; sleep 0.5; key Return; }
# start_viewer NAME ARGS...: `view ARGS` in the background, its output in $OUT/viewer_NAME.*
start_viewer() {
    local name=$1
    shift
    env "${VIEW_ENV[@]}" "$HS" view "$@" >"$OUT/viewer_$name.out" 2>"$OUT/viewer_$name.err" &
    VIEWER=$!
    trap cleanup EXIT
}
# end_viewer NAME: waits for it, which must exit 0.
end_viewer() {
    wait $VIEWER
    local rc=$?
    [ $rc -eq 0 ] && pass "the $1 viewer: exit 0" || fail "the $1 viewer exited with $rc: $(head -c 300 "$OUT/viewer_$1.err")"
    trap - EXIT
}

# The summary line and the exit status: 1 when any check failed.
finish() {
    if [ $failures -gt 0 ]; then
        echo "$failures check(s) failed; screenshots and the viewers' logs are in $OUT"
        exit 1
    fi
    echo "all $1 checks passed"
}
