# What the viewer's frame-time benchmarks share, sourced after they set HS (the hullscope
# binary) and OUT (their folder): the virtual X server they run in, starting a viewer that
# records --stats and waiting for its window, and closing it.

if [ -z "${HULLSCOPE_BENCH_INNER:-}" ]; then
    HULLSCOPE_BENCH_INNER=1 exec xvfb-run -a -s "-screen 0 1400x860x24 -nolisten tcp -noreset" "$0" "$@"
fi

# bench_view ARGS...: `view ARGS --stats $OUT/stats.json` in the background; sets X and Y to its
# window's place once the window is up and focused, after a settling pause.
bench_view() {
    "$HS" view "$@" --stats "$OUT/stats.json" 2>"$OUT/viewer.err" &
    BENCH_PID=$!
    local wid=
    for _ in $(seq 1 300); do wid=$(xdotool search --name '^hullscope' 2>/dev/null | head -1); [ -n "$wid" ] && break; sleep 0.1; done
    [ -n "$wid" ] || { echo "no window"; cat "$OUT/viewer.err"; exit 1; }
    xdotool windowfocus --sync "$wid" 2>/dev/null || true
    sleep 2
    eval "$(xdotool getwindowgeometry --shell "$wid")"
}

# Closes the viewer (Ctrl+Q asks with a run shown), waits for it, prints the stats.
bench_quit() {
    xdotool key ctrl+q
    sleep 0.5
    xdotool key Return
    wait $BENCH_PID
    cat "$OUT/stats.json"
}
