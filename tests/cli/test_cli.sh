#!/usr/bin/env bash
# The hullscope command run as a user would: exit codes, messages, output files, determinism.
# Usage: test_cli.sh PATH/TO/hullscope TESTS/DATA/DIR
set -u

if [[ $# -ne 2 ]]; then
    echo "usage: $0 HULLSCOPE DATA_DIR" >&2
    exit 2
fi
HS=$1
DATA=$2
TMP=$(mktemp -d "${TMPDIR:-/tmp}/hullscope_cli.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $1"; }
fail() { failed=$((failed + 1)); echo "FAIL $1"; shift; for line in "$@"; do echo "     $line"; done; }

# run NAME EXPECTED_EXIT CMD...: runs CMD with stdout and stderr in $TMP/out and $TMP/err.
run() {
    local name=$1 want=$2
    shift 2
    "$@" >"$TMP/out" 2>"$TMP/err"
    local got=$?
    if [[ $got -eq $want ]]; then
        pass "$name (exit $got)"
        return 0
    fi
    fail "$name: exit $got, expected $want" "command: $*" "stderr: $(head -c 400 "$TMP/err")"
    return 1
}

# expect NAME PYTHON_CONDITION: evaluated with `out` (stdout text), `err` (stderr text),
# `last` (the last stdout line parsed as JSON, or None) and `lines` (stdout lines).
expect() {
    local name=$1 cond=$2
    if python3 - "$TMP/out" "$TMP/err" "$cond" <<'EOF'; then pass "$name"; else fail "$name" "condition: $cond" "stdout: $(head -c 300 "$TMP/out")" "stderr: $(head -c 300 "$TMP/err")"; fi
import json, sys
out = open(sys.argv[1]).read()
err = open(sys.argv[2]).read()
lines = out.splitlines()
try:
    last = json.loads(lines[-1])
except Exception:
    last = None
try:
    ok = eval("(" + sys.argv[3] + "\n)")  # parenthesised: conditions span lines
except Exception as e:
    print("     " + type(e).__name__ + ": " + str(e))
    ok = False
sys.exit(0 if ok else 1)
EOF
}

points() { printf '%s\n' "$@" >"$TMP/$FILE"; }

# ---- hulls of committed files -----------------------------------------------------------------

run "hull cube8.xyz" 0 "$HS" hull "$DATA/cube8.xyz" &&
    expect "cube8: one JSON line, the cube" \
        'len(lines) == 1 and last["status"] == "ok" and last["points"] == 12 and last["dimension"] == 3
         and (last["vertices"], last["faces"], last["edges"]) == (8, 6, 12) and last["ms"] >= 0
         and all(k in last for k in ["merges", "inverted_repairs", "iterations", "tolerance"])'

run "hull octahedron.qhull --check --repeat 3" 0 "$HS" hull "$DATA/octahedron.qhull" --check --repeat 3 &&
    expect "octahedron: checked" \
        'last["status"] == "ok" and (last["vertices"], last["faces"], last["edges"]) == (6, 8, 12)
         and last["check"] == "passed" and last["checked_iterations"] == last["iterations"]'

run "hull --eps 0.001" 0 "$HS" hull "$DATA/cube8.xyz" --eps 0.001 &&
    expect "--eps is the tolerance" 'last["tolerance"] == 0.001'

run "hull - (stdin)" 0 "$HS" hull - <"$DATA/cube8.xyz" &&
    expect "stdin: the cube" 'last["vertices"] == 8'

if command -v rbox >/dev/null; then
    rbox 100 D3 >"$TMP/rbox100"
    run "rbox 100 D3 | hullscope hull - --check" 0 "$HS" hull - --check <"$TMP/rbox100" &&
        expect "rbox 100: checked" 'last["points"] == 100 and last["check"] == "passed" and last["faces"] >= 4'
    rbox 30 D2 >"$TMP/rbox2d"
    run "rbox 30 D2: 2-D input has no hull" 4 "$HS" hull "$TMP/rbox2d"
else
    echo "skip rbox not found: the rbox pipe cases did not run"
fi

# ---- output files -----------------------------------------------------------------------------

run "hull --out x.off" 0 "$HS" hull "$DATA/cube8.xyz" --out "$TMP/x.off"
python3 - "$TMP/x.off" <<'EOF' && pass "x.off is a valid OFF of the cube" || fail "x.off is a valid OFF of the cube" "$(head -c 300 "$TMP/x.off")"
import sys
tok = open(sys.argv[1]).read().split()
assert tok[0] == "OFF", tok[:1]
v, f, e = map(int, tok[1:4])
assert (v, f, e) == (8, 6, 0), (v, f, e)
coords = [float(t) for t in tok[4:4 + 3 * v]]
rest = tok[4 + 3 * v:]
faces = []
while rest:
    k = int(rest[0]); faces.append([int(i) for i in rest[1:1 + k]]); rest = rest[1 + k:]
assert len(faces) == f and all(len(x) >= 3 and all(0 <= i < v for i in x) for x in faces), faces
# Every edge used once in each direction: a closed, consistently oriented surface.
edges = [(a[i], a[(i + 1) % len(a)]) for a in faces for i in range(len(a))]
assert len(set(edges)) == len(edges) and all((b, a) in set(edges) for a, b in edges)
EOF

run "hull --out x.obj" 0 "$HS" hull "$DATA/octahedron.qhull" --out "$TMP/x.obj"
grep -c '^f ' "$TMP/x.obj" | grep -qx 8 && pass "x.obj has 8 faces" || fail "x.obj has 8 faces" "$(head -5 "$TMP/x.obj")"

run "hull --out x.json" 0 "$HS" hull "$DATA/octahedron.qhull" --out "$TMP/x.json"
python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["counts"]["faces"] == 8 and len(d["half_edges"]) == 24' \
    "$TMP/x.json" && pass "x.json parses" || fail "x.json parses"

# ---- events -----------------------------------------------------------------------------------

run "events cube8.xyz" 0 "$HS" events "$DATA/cube8.xyz" &&
    expect "events: JSON lines with a type, simplex first, done last" \
        'len(lines) > 3 and all(isinstance(json.loads(l), dict) and "type" in json.loads(l) for l in lines)
         and json.loads(lines[0])["type"] == "initial_simplex" and json.loads(lines[-1])["type"] == "done"'
cp "$TMP/out" "$TMP/events1"
run "events again" 0 "$HS" events "$DATA/cube8.xyz"
cmp -s "$TMP/out" "$TMP/events1" && pass "events are byte-identical twice" || fail "events are byte-identical twice"

if command -v rbox >/dev/null; then
    rbox 500 s D3 >"$TMP/sphere"
    "$HS" events "$TMP/sphere" >"$TMP/ev1" 2>/dev/null
    "$HS" events - <"$TMP/sphere" >"$TMP/ev2" 2>/dev/null
    [[ -s "$TMP/ev1" ]] && cmp -s "$TMP/ev1" "$TMP/ev2" &&
        pass "events of 500 sphere points: identical from a file and from stdin" ||
        fail "events of 500 sphere points: identical from a file and from stdin"
fi

# ---- demo and help ----------------------------------------------------------------------------

run "no arguments runs the demo" 0 "$HS" &&
    expect "demo: readable text, then the JSON line" \
        'len(lines) > 3 and "face" in out and last["status"] == "ok" and last["vertices"] == 8'
run "demo" 0 "$HS" demo
run "--help" 0 "$HS" --help &&
    expect "--help names the subcommands and exit codes" \
        'all(w in out for w in ["hull", "events", "demo", "Exit codes"])'
run "hull --help" 0 "$HS" hull --help &&
    expect "hull --help lists its options" 'all(w in out for w in ["--eps", "--out", "--check", "--repeat"])'

# ---- bad usage: exit 2 ------------------------------------------------------------------------

run "unknown subcommand" 2 "$HS" frobnicate
run "unknown option" 2 "$HS" hull "$DATA/cube8.xyz" --frob
run "hull without FILE" 2 "$HS" hull
run "--repeat 0" 2 "$HS" hull "$DATA/cube8.xyz" --repeat 0
run "--repeat abc" 2 "$HS" hull "$DATA/cube8.xyz" --repeat abc
run "--eps -1" 2 "$HS" hull "$DATA/cube8.xyz" --eps -1
run "--eps nan" 2 "$HS" hull "$DATA/cube8.xyz" --eps nan
run "--eps inf" 2 "$HS" hull "$DATA/cube8.xyz" --eps inf
run "--out with an unknown extension" 2 "$HS" hull "$DATA/cube8.xyz" --out "$TMP/x.stl"
[[ ! -e "$TMP/x.stl" ]] && pass "nothing written for x.stl" || fail "nothing written for x.stl"

# ---- unreadable or malformed input: exit 3 ----------------------------------------------------

run "missing file" 3 "$HS" hull "$TMP/no-such-file.xyz" &&
    expect "missing file: named" '"hullscope: " in err and "no-such-file.xyz" in err'
run "a directory" 3 "$HS" hull "$TMP"

FILE=nan.xyz points "0 0 0" "1 0 0" "0 nan 1" "0 0 1"
run "NaN coordinate" 3 "$HS" hull "$TMP/nan.xyz" &&
    expect "NaN: line and reason" '"nan.xyz:3:" in err and "not finite" in err'

FILE=bad.xyz points "0 0 0" "1 0 0" "# comment" "0 1.2.3 1" "0 0 1"
run "malformed number" 3 "$HS" hull "$TMP/bad.xyz" &&
    expect "malformed: line and token" '"bad.xyz:4:" in err and "1.2.3" in err'

FILE=short.xyz points "0 0 0" "1 0 0" "0 1" "0 0 1"
run "missing coordinate" 3 "$HS" hull "$TMP/short.xyz" &&
    expect "missing coordinate: line" '"short.xyz:3:" in err'

FILE=trunc.txt points "3 rbox 10 D3" "10" "0 0 0" "1 0 0" "0 1 0" "0 0 1"
run "truncated: header count too large" 3 "$HS" hull "$TMP/trunc.txt" &&
    expect "truncated: says how many" '"header says 10 points but the file holds 4" in err'

: >"$TMP/empty.xyz"
run "empty file" 3 "$HS" hull "$TMP/empty.xyz"
run "events on a malformed file" 3 "$HS" events "$TMP/bad.xyz"
python3 -c 'import random, sys; r = random.Random(1); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(2000)))' >"$TMP/random.bin"
run "binary junk" 3 "$HS" hull "$TMP/random.bin"

# ---- no hull: exit 4 --------------------------------------------------------------------------

FILE=three.xyz points "0 0 0" "1 0 0" "0 1 0"
run "three points" 4 "$HS" hull "$TMP/three.xyz" &&
    expect "three points: says why" 'err.startswith("hullscope: ") and len(err.strip()) > 12'

FILE=flat.xyz points "0 0 0" "1 0 0" "0 1 0" "1 1 0" "0.5 0.5 0"
run "coplanar points" 4 "$HS" hull "$TMP/flat.xyz" &&
    expect "coplanar: says why" 'err.startswith("hullscope: ")'
run "coplanar points, events" 4 "$HS" events "$TMP/flat.xyz"

FILE=same.xyz points "1 2 3" "1 2 3" "1 2 3" "1 2 3" "1 2 3"
run "coincident points" 4 "$HS" hull "$TMP/same.xyz"

FILE=line.xyz points "0 0 0" "1 1 1" "2 2 2" "3 3 3" "4 4 4"
run "collinear points --check" 4 "$HS" hull "$TMP/line.xyz" --check

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
