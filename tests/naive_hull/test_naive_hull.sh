#!/usr/bin/env bash
# A QuickHull that is not hullscope's, seen through hullscope: naive_quickhull (float, no merging)
# writes its stream with src/emit/hullscope_emit.h; `check` passes it on a random ball and names
# its first broken step on a lattice and a thin slab, the same on every run, through a trace too;
# `render` and the viewer show that step; malformed streams and inputs are refused with their
# line; every line validates against the JSON Schema (when Python's jsonschema is installed).
#
#   test_naive_hull.sh HULLSCOPE NAIVE_QUICKHULL SCHEMA.json
#
# The viewer part needs xvfb-run, xdotool and ImageMagick, as tests/ui/test_viewer_e2e.sh does.
set -u
if [[ $# -ne 3 ]]; then
    echo "usage: $0 HULLSCOPE NAIVE_QUICKHULL SCHEMA.json" >&2
    exit 2
fi
HS=$(realpath "$1")
NAIVE=$(realpath "$2")
SCHEMA=$(realpath "$3")
# pass, fail and run (stdout in $TMP/out, stderr in $TMP/err), shared with the CLI tests; the
# work happens in TMP, so out and err are the files of the last run.
HULLSCOPE_HELPERS_NO_ARGS=1 source "$(dirname "$(realpath "$0")")/../cli/cli_helpers.sh"
cd "$TMP" || exit 1

# A field of the JSON line in FILE: json_get FILE 'python expression of j'.
json_get() { python3 -c 'import json, sys; j = json.loads(open(sys.argv[1]).read().splitlines()[-1]); print(eval(sys.argv[2]))' "$1" "$2"; }

# ---- inputs -----------------------------------------------------------------------------------

"$HS" gen ball --n 500 --seed 1 --out ball.txt
"$HS" gen lattice --k 5 --out lattice.txt
# The same lattice turned by 0.7 rad about z, then 0.2 about x: its facets are no longer
# axis-aligned, so float rounding is no longer exact on them.
awk 'NR <= 2 { print; next } {
    x1 = cos(0.7) * $1 - sin(0.7) * $2; y1 = sin(0.7) * $1 + cos(0.7) * $2
    printf "%.17g %.17g %.17g\n", x1, cos(0.2) * y1 - sin(0.2) * $3, sin(0.2) * y1 + cos(0.2) * $3
}' lattice.txt >turned_lattice.txt
# A slab 1 x 1 x 1e-4.
"$HS" gen cube --n 1000 --seed 1 |
    awk 'NR <= 2 { print; next } { printf "%.17g %.17g %.17g\n", $1 / 2, $2 / 2, $3 * 5e-5 }' >slab.txt

# ---- the naive hull's own command line ----------------------------------------------------------

run "naive_quickhull without arguments" 2 "$NAIVE"
run "naive_quickhull on a missing file" 3 "$NAIVE" missing.txt x.jsonl
printf '0 0 0\n1 0 0\n1 2 x\n0 0 1\n' >bad.txt
run "naive_quickhull on a line that is not three numbers" 3 "$NAIVE" bad.txt x.jsonl &&
    { grep -q 'bad.txt:3:' err && pass "  the message names the line (bad.txt:3)" || fail "  no line in: $(cat err)"; }
printf '0 0 0\n1 0 0\n0 1 0\n' >three.txt
run "naive_quickhull on three points" 4 "$NAIVE" three.txt x.jsonl
printf '0 0 0\n1 0 0\n0 1 0\n1 1 0\n0.5 0.5 0\n' >flat.txt
run "naive_quickhull on a flat input" 4 "$NAIVE" flat.txt flat.jsonl &&
    { [[ ! -e flat.jsonl ]] && pass "  and leaves no stream" || fail "  flat.jsonl was left behind"; }
run "naive_quickhull on a stream it cannot write" 1 "$NAIVE" ball.txt /nonexistent/dir/x.jsonl

# ---- check: passes the ball, names the broken step on the lattice and the slab ----------------

run "naive ball" 0 "$NAIVE" ball.txt ball.jsonl
run "check the naive ball" 0 "$HS" check ball.jsonl &&
    { [[ $(json_get out 'j["check"], j["finished"], j["points"]') == "('passed', True, 500)" ]] &&
        pass "  passed, finished, 500 points" || fail "  unexpected line: $(cat out)"; }

run "naive integer lattice" 0 "$NAIVE" lattice.txt lattice.jsonl
# Its facets are axis-aligned and its coordinates small integers, so every float operation on
# them is exact: the naive hull is right here, and the turned lattice below is what breaks it.
run "check the naive integer lattice (float is exact on it)" 0 "$HS" check lattice.jsonl

# judge NAME POINTS: the naive stream NAME.jsonl of POINTS fails check with a finding naming a
# step, face, point and distance; sets STEP and FINDING (the finding as JSON).
judge() {
    local name=$1 points=$2
    run "naive $name" 0 "$NAIVE" "$points" "$name.jsonl" || return 1
    run "check the naive $name" 1 "$HS" check "$name.jsonl" || return 1
    cp out "$name.check"
    if [[ $(json_get out '"ok" if j["check"] == "failed" and all(k in j["finding"] for k in ("step", "face", "point", "distance", "limit")) and j["finding"]["distance"] > j["finding"]["limit"] else "no"') == ok ]]; then
        pass "  $name: the finding names step, face, point, distance above its limit: $(json_get out 'j["finding"]["detail"]')"
    else
        fail "  $name: finding incomplete" "$(cat out)"
    fi
    grep -q "step $(json_get out 'j["finding"]["step"]')" err && pass "  $name: standard error names the step" ||
        fail "  $name: stderr does not name the step" "$(cat err)"
    STEP=$(json_get out 'j["finding"]["step"]')
    FINDING=$(json_get out 'json.dumps(j["finding"], sort_keys=True)')
    # Determinism: the same input gives the same stream, byte for byte, and the same finding.
    "$NAIVE" "$points" "$name.again.jsonl" && cmp -s "$name.jsonl" "$name.again.jsonl" &&
        pass "  $name: a rerun writes the same stream" || fail "  $name: a rerun's stream differs"
    "$HS" check "$name.again.jsonl" >out 2>err
    [[ $(json_get out 'json.dumps(j["finding"], sort_keys=True)') == "$FINDING" ]] &&
        pass "  $name: a rerun's check finds the same step ($STEP)" || fail "  $name: a rerun's finding differs" "$(cat out)"
    # Through a trace: the stream as recorded, judged the same.
    run "  trace $name.jsonl" 0 "$HS" trace "$name.jsonl" --out "$name.trace" &&
        run "  check $name.trace" 1 "$HS" check "$name.trace" &&
        { [[ $(json_get out 'json.dumps(j["finding"], sort_keys=True)') == "$FINDING" ]] &&
            pass "  $name: the trace gives the same finding" || fail "  $name: the trace's finding differs" "$(cat out)"; }
}

judge turned_lattice turned_lattice.txt
LATTICE_STEP=$STEP
judge slab slab.txt
SLAB_STEP=$STEP
# What this naive hull gets wrong, found again (a change in it or in check shows here first).
[[ $(json_get turned_lattice.check 'j["finding"]["what"]') == outside ]] &&
    pass "turned lattice: a point dropped as interior is far outside ($(json_get turned_lattice.check 'j["finding"]["distance"]'))" ||
    fail "turned lattice: finding $(cat turned_lattice.check)"
[[ $(json_get slab.check 'j["finding"]["what"]') == convex ]] &&
    pass "slab: a sliver of the cone is concave against a face it was not merged with" ||
    fail "slab: finding $(cat slab.check)"

# ---- render: the broken step drawn -------------------------------------------------------------

# The finding's step is the stage event that closed the broken stage: the state before it,
# step STEP - 1, is the broken hull.
for name in turned_lattice slab; do
    step=$([[ $name == slab ]] && echo $((SLAB_STEP - 1)) || echo $((LATTICE_STEP - 1)))
    run "render $name at its broken step $step" 0 "$HS" render "$name.jsonl" --step "$step" --out "$name.png" &&
        { [[ $(json_get out 'j["step"]') == "$step" ]] && pass "  the PNG is of step $step" || fail "  rendered $(cat out)"; }
    colours=$(identify -format '%k' "$name.png" 2>/dev/null)
    [[ "$colours" =~ ^[0-9]+$ && $colours -gt 50 ]] && pass "  $name.png is not blank ($colours colours)" ||
        fail "  $name.png has ${colours:-no} colours"
    run "  render $name at step 1" 0 "$HS" render "$name.jsonl" --step 1 --out "$name.step1.png"
    run "  the broken step's picture differs from step 1's (--compare exits 1)" 1 \
        "$HS" render "$name.jsonl" --step "$step" --out "$name.again.png" --compare "$name.step1.png"
    run "  and is the same when drawn again (--compare exits 0)" 0 \
        "$HS" render "$name.jsonl" --step "$step" --out "$name.again.png" --compare "$name.png"
done

# ---- malformed streams -------------------------------------------------------------------------

head -n 12 slab.jsonl >truncated.jsonl
tail -n 1 slab.jsonl | head -c 40 >>truncated.jsonl
run "check a stream whose last line is cut" 3 "$HS" check truncated.jsonl &&
    { grep -q 'truncated.jsonl:13:' err && pass "  the message names line 13" || fail "  no line 13 in: $(cat err)"; }
head -n 20 slab.jsonl >stopped.jsonl
run "check a stream that stops early" 1 "$HS" check stopped.jsonl &&
    { [[ $(json_get out 'j["finding"]["what"]') == incomplete ]] && pass "  reported incomplete" ||
        fail "  not reported incomplete: $(cat out)"; }
sed '5s/"faces"/"facez"/' ball.jsonl >misspelt.jsonl
run "check a stream with a misspelt field" 3 "$HS" check misspelt.jsonl &&
    { grep -q 'misspelt.jsonl:5:.*facez' err && pass "  the message names line 5 and the field" || fail "  $(cat err)"; }

# ---- the JSON Schema ---------------------------------------------------------------------------

if python3 -c 'import jsonschema' 2>/dev/null; then
    "$HS" events ball.txt >hullscope_ball.jsonl
    run "every line of the naive streams and of hullscope's own validates against the schema" 0 python3 - "$SCHEMA" \
        ball.jsonl turned_lattice.jsonl slab.jsonl hullscope_ball.jsonl <<'EOF'
import json, sys, jsonschema
validator = jsonschema.Draft202012Validator(json.load(open(sys.argv[1])))
for path in sys.argv[2:]:
    for number, line in enumerate(open(path), 1):
        for error in validator.iter_errors(json.loads(line)):
            sys.exit(f"{path}:{number}: {error.message[:300]}")
EOF
    run "the schema refuses the misspelt field" 0 python3 - "$SCHEMA" misspelt.jsonl <<'EOF'
import json, sys, jsonschema
validator = jsonschema.Draft202012Validator(json.load(open(sys.argv[1])))
lines = open(sys.argv[2]).read().splitlines()
sys.exit(0 if not validator.is_valid(json.loads(lines[4])) and validator.is_valid(json.loads(lines[3])) else 1)
EOF
else
    echo "skip Python's jsonschema is not installed (Debian: python3-jsonschema): the schema was not tried"
fi

# ---- the viewer --------------------------------------------------------------------------------

viewer() {
    local missing=
    for tool in xvfb-run xdotool import identify; do command -v $tool >/dev/null || missing="$missing $tool"; done
    if [[ -n "$missing" ]]; then
        fail "the viewer part needs$missing (.ci/install-deps installs them)"
        return
    fi
    local step=$((LATTICE_STEP - 1))
    # One window at the broken step; the title names the step shown.
    xvfb-run -a -s "-screen 0 1400x860x24 -nolisten tcp -noreset" bash -c '
        "$1" view "$2" --step "$3" --quit-after 20 --stats stats.json >viewer.out 2>viewer.err &
        viewer=$!
        for _ in $(seq 1 150); do
            wid=$(xdotool search --name "^hullscope" 2>/dev/null | head -1)
            [[ -n $wid ]] && xdotool getwindowname "$wid" | grep -q "step $3/" && break
            sleep 0.1
        done
        [[ -n $wid ]] && xdotool getwindowname "$wid" >title.txt
        sleep 1
        import -window root viewer.png
        kill $viewer 2>/dev/null; wait $viewer 2>/dev/null; true
    ' _ "$HS" turned_lattice.jsonl "$step"
    grep -q "step $step/" title.txt 2>/dev/null && pass "the viewer opens the turned lattice at step $step ($(cat title.txt))" ||
        fail "the viewer's title is not at step $step: '$(cat title.txt 2>/dev/null)'" "$(head -c 400 viewer.err)"
    local colours
    colours=$(identify -format '%k' viewer.png 2>/dev/null)
    [[ "$colours" =~ ^[0-9]+$ && $colours -gt 50 ]] && pass "  its window is drawn ($colours colours)" ||
        fail "  the screenshot has ${colours:-no} colours"
}
viewer

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
