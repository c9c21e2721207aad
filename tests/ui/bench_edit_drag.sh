#!/bin/bash
# Frame times of the viewer while edit mode drags a point of a 1,000-vertex hull, under Xvfb
# (Mesa's llvmpipe when there is no GPU): 1,000 points on a sphere (every one a vertex), edit
# mode on (E), a point added by a click in the middle of the view, then dragged about for 80
# moves 50 ms apart (the hull built and drawn again at every frame the point moves), released
# (one move edit), and the window closed.
#
#   bench_edit_drag.sh HULLSCOPE [OUT_DIR]
#
# Prints the viewer's --stats JSON (milliseconds: median, 95th percentile, maximum):
# "edit_move_frames" are the frames in which the held point moved (its hull built and drawn
# again), "edit_drag_frames" every frame while it was held, "edit_hull_builds" the builds alone
# (the hull, its replay and scene). Exits 1 when too few moves were measured.
set -eu
HS=$(realpath "$1"); OUT=${2:-/tmp/hullscope-bench-edit}
mkdir -p "$OUT"; OUT=$(realpath "$OUT")
source "$(dirname "$0")/bench_common.sh"
"$HS" gen sphere --n 1000 --seed 1 --out "$OUT/sphere1000.txt" >/dev/null
bench_view "$OUT/sphere1000.txt"
xdotool key e
sleep 1.5
cx=$((X + 680)); cy=$((Y + 380))
# A click adds a point just outside the face under the cursor, on the ray through it.
xdotool mousemove $cx $cy sleep 0.3 mousedown 1 sleep 0.15 mouseup 1
sleep 1.5
# The drag: 80 moves about a circle of 60 pixels.
xdotool mousemove $cx $cy sleep 0.3 mousedown 1 sleep 0.3
moves=$(python3 -c "import math
for i in range(1, 81): a = i * 0.157; print(round(60 * math.sin(a)), round(60 * (1 - math.cos(a))))")
while read -r dx dy; do
    xdotool mousemove $((cx + dx)) $((cy + dy))
    sleep 0.05
done <<<"$moves"
xdotool mouseup 1
sleep 1.5
bench_quit
python3 -c 'import json,sys; sys.exit(json.load(open(sys.argv[1]))["edit_move_frames"]["count"] < 20)' "$OUT/stats.json" ||
    { echo "too few drag frames measured: was a point under the cursor?"; exit 1; }
