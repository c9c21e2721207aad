#!/bin/bash
# Frame times of the viewer under Xvfb (Mesa's llvmpipe when there is no GPU), measured as a
# person would meet them: a run of FILE opened at its middle step, the mouse hovering over the
# panels (frames that only draw the panels), an orbit drag (the 3-D view drawn every frame,
# single-sampled while it moves), steps by the Right key half a second apart (key press to the
# new frame), and the still picture drawn again in full after each motion.
#
#   bench_viewer.sh HULLSCOPE FILE [OUT_DIR]
#
# Prints the viewer's --stats JSON (milliseconds: median, 95th percentile, maximum).
set -eu
HS=$(realpath "$1"); FILE=$(realpath "$2"); OUT=${3:-/tmp/hullscope-bench-viewer}
mkdir -p "$OUT"; OUT=$(realpath "$OUT")
source "$(dirname "$0")/bench_common.sh"
steps=$("$HS" trace "$FILE" --out "$OUT/run.trace" | python3 -c 'import json,sys; print(json.loads(sys.stdin.read())["events"])')
bench_view "$OUT/run.trace" --step $((steps / 2)) ${VIEW_ARGS:-}
sleep 1
# Hover over the right panel: ImGui frames, the 3-D view copied.
for i in $(seq 1 20); do xdotool mousemove $((X + 1200)) $((Y + 300 + i * 5)); sleep 0.05; done
# Orbit: 40 moves.
cx=$((X + 680)); cy=$((Y + 380))
xdotool mousemove $cx $cy mousedown 1
for i in $(seq 1 40); do xdotool mousemove $((cx + i * 4)) $((cy + i)); sleep 0.05; done
xdotool mouseup 1
sleep 1
# Steps, half a second apart (the still picture is redrawn in between).
for i in $(seq 1 12); do xdotool key Right; sleep 0.5; done
sleep 0.5
bench_quit
