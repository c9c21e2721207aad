#!/usr/bin/env bash
# The hullscope command run as a user would: exit codes, messages, output files, determinism.
# Usage: test_cli.sh PATH/TO/hullscope TESTS/DATA/DIR
set -u

# HS, DATA, TMP; pass, fail, run NAME EXPECTED_EXIT CMD..., expect NAME PYTHON_CONDITION
source "$(dirname "$0")/cli_helpers.sh"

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
    run "rbox 30 D2: its 2-D hull" 0 "$HS" hull "$TMP/rbox2d" --check &&
        expect "rbox 30 D2: a polygon in z = 0, checked" \
            'last["dimension"] == 2 and last["affine_dimension"] == 2 and last["fallback"] == "none" and last["faces"] == 2
             and last["vertices"] == last["edges"] >= 3 and last["check"] == "passed" and err == ""'
else
    echo "skip rbox not found: the rbox pipe cases did not run"
fi

# ---- OFF, OBJ and PLY -------------------------------------------------------------------------

cube='(last["vertices"], last["faces"], last["edges"]) == (8, 6, 12) and last["status"] == "ok"'
run "hull cube.off" 0 "$HS" hull "$DATA/cube.off" && expect "cube.off: the cube" "last['points'] == 8 and $cube"
run "hull cube.obj" 0 "$HS" hull "$DATA/cube.obj" && expect "cube.obj: the cube and its interior point" "last['points'] == 9 and $cube"
run "hull cube_ascii.ply" 0 "$HS" hull "$DATA/cube_ascii.ply" && expect "cube_ascii.ply: the cube" "last['points'] == 8 and $cube"
run "hull - <cube.off (by content)" 0 "$HS" hull - <"$DATA/cube.off" && expect "stdin OFF: the cube" "last['points'] == 8 and $cube"
run "hull - <cube.obj (by content)" 0 "$HS" hull - <"$DATA/cube.obj" && expect "stdin OBJ: the cube" "last['points'] == 9 and $cube"
run "events cube_ascii.ply" 0 "$HS" events "$DATA/cube_ascii.ply" &&
    expect "events of a PLY: the header, setup, ..., done" '"hullscope_stream" in json.loads(lines[0]) and json.loads(lines[1])["type"] == "stage" and json.loads(lines[3])["type"] == "dimension" and last["type"] == "done"'

# A binary PLY written here: a double x, float y and z, scalar properties of every other type
# around them, an element before the vertices and faces after them; the cube plus a point inside.
# Usage: ply_binary PATH [FORMAT] [VERTEX_COUNT_IN_HEADER] [BODY_BYTES_TO_DROP]
ply_binary() {
    python3 - "$@" <<'PY'
import struct, sys
path = sys.argv[1]
fmt = sys.argv[2] if len(sys.argv) > 2 else "binary_little_endian"
verts = [(x, y, z) for z in (-1, 1) for y in (-1, 1) for x in (-1, 1)] + [(0.5, 0.25, -0.125)]
count = int(sys.argv[3]) if len(sys.argv) > 3 else len(verts)
header = ("ply\nformat %s 1.0\ncomment made by test_cli.sh\n"
          "element camera 1\nproperty float focal\nproperty list uchar int pixels\n"
          "element vertex %d\nproperty char a\nproperty double x\nproperty uchar b\nproperty float32 y\n"
          "property short c\nproperty ushort d\nproperty float z\nproperty int e\nproperty uint f\n"
          "property int8 g\nproperty uint8 h\nproperty int16 i\nproperty uint16 j\nproperty int32 k\n"
          "property uint32 l\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n") % (fmt, count)
body = struct.pack("<fB2i", 35.0, 2, 640, 480)
for i, (x, y, z) in enumerate(verts):
    body += struct.pack("<bdBfhHfiIbBhHiI", -i, x, i, y, -i, i, z, -i, i, -i, i, -i, i, -i, i)
body += struct.pack("<B3i", 3, 0, 1, 2) + struct.pack("<B3i", 3, 0, 2, 3)
drop = int(sys.argv[4]) if len(sys.argv) > 4 else 0
open(path, "wb").write(header.encode() + body[:len(body) - drop])
PY
}
ply_binary "$TMP/cube.ply"
run "hull cube.ply (binary)" 0 "$HS" hull "$TMP/cube.ply" && expect "binary PLY: the cube and a point inside" "last['points'] == 9 and $cube"
run "hull - <cube.ply (binary on stdin)" 0 "$HS" hull - <"$TMP/cube.ply" && expect "binary PLY on stdin: the cube" "last['points'] == 9 and $cube"
cp "$TMP/cube.ply" "$TMP/cube.points"
run "hull cube.points (binary PLY by content)" 0 "$HS" hull "$TMP/cube.points" && expect "PLY by content: the cube" "last['points'] == 9 and $cube"
cp "$TMP/cube.ply" "$TMP/CUBE.PLY"
run "hull CUBE.PLY (extension in capitals)" 0 "$HS" hull "$TMP/CUBE.PLY" && expect "CUBE.PLY: the cube" "last['points'] == 9 and $cube"

ply_binary "$TMP/short.ply" binary_little_endian 9 100
run "binary PLY cut short" 3 "$HS" hull "$TMP/short.ply" &&
    expect "cut short: says where and by how much" '"short.ply: byte " in err and "short of 9 vertices" in err'
ply_binary "$TMP/huge.ply" binary_little_endian 1000000000
run "binary PLY claiming 10^9 vertices" 3 "$HS" hull "$TMP/huge.ply" &&
    expect "10^9 vertices: refused before allocating" '"short of 1000000000 vertices" in err and "out of memory" not in err'
ply_binary "$TMP/big.ply" binary_big_endian
run "big-endian PLY" 3 "$HS" hull "$TMP/big.ply" &&
    expect "big-endian: line and reason" '"big.ply:2:" in err and "binary_big_endian is not supported" in err'
sed 's/^property float y$/property int y/' "$DATA/cube_ascii.ply" >"$TMP/inty.ply"
run "PLY with an int coordinate" 3 "$HS" hull "$TMP/inty.ply" &&
    expect "int y: line and reason" '"inty.ply:7:" in err and "only float or double" in err'

head -n 10 "$DATA/cube.off" >"$TMP/short.off"
run "OFF cut short in its vertices" 3 "$HS" hull "$TMP/short.off" &&
    expect "short OFF: line and counts" '"short.off:3:" in err and "header says 8 vertices but the body holds 7" in err'
sed '/^-1  1  1$/d' "$DATA/cube.off" >"$TMP/missing.off"
run "OFF with a vertex line missing before its faces" 3 "$HS" hull "$TMP/missing.off" &&
    expect "missing vertex: counts" '"missing.off:3:" in err and "header says 8 vertices and 6 faces (14 lines) but the body holds 13" in err'
sed 's/^ 1  1  1$/ 1 nan 1/' "$DATA/cube.off" >"$TMP/nan.off"
run "OFF with a NaN" 3 "$HS" hull "$TMP/nan.off" && expect "NaN in OFF: line" '"nan.off:11:" in err and "not finite" in err'
cp "$DATA/cube8.xyz" "$TMP/points.OFF"
run "the extension wins: cube8.xyz named .OFF" 3 "$HS" hull "$TMP/points.OFF" &&
    expect "not OFF: says what it expected" '"points.OFF:3:" in err and "expected the OFF header" in err'
printf 'v 0 0 0\nv 1 0\n' >"$TMP/bad.obj"
run "OBJ with a short v line" 3 "$HS" hull "$TMP/bad.obj" && expect "short v: line" '"bad.obj:2:" in err and "3 coordinates" in err'
run "hull --help names the input formats" 0 "$HS" hull --help &&
    expect "--help: every format" 'all(w in out for w in ["OFF", "COFF", "OBJ", "PLY", "binary_little_endian", "qhull/rbox"])'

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
    expect "events: the stream header, then JSON lines with a type: setup, search, dimension, simplex first, done last" \
        'len(lines) > 6 and json.loads(lines[0])["hullscope_stream"] == 3 and len(json.loads(lines[0])["points"]) == 12
         and all(isinstance(json.loads(l), dict) and "type" in json.loads(l) for l in lines[1:])
         and json.loads(lines[1])["type"] == "stage" and json.loads(lines[1])["kind"] == "setup"
         and json.loads(lines[2])["type"] == "simplex_search" and json.loads(lines[3])["type"] == "dimension"
         and json.loads(lines[3])["dimension"] == 3 and json.loads(lines[3])["fallback"] == "none"
         and json.loads(lines[4])["type"] == "faces_created" and len(json.loads(lines[4])["planes"]) == 4
         and json.loads(lines[-1])["type"] == "done"'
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

# ---- events of a trace -------------------------------------------------------------------------
"$HS" trace "$DATA/cube8.xyz" --out "$TMP/cube8.trace" >/dev/null 2>&1
"$HS" events "$DATA/cube8.xyz" >"$TMP/ev_points" 2>/dev/null
run "events of a trace" 0 "$HS" events "$TMP/cube8.trace" &&
    cmp -s "$TMP/out" "$TMP/ev_points" && pass "events of a trace: the lines of its point file" ||
    fail "events of a trace: the lines of its point file"
run "events - of a trace" 0 "$HS" events - <"$TMP/cube8.trace" &&
    cmp -s "$TMP/out" "$TMP/ev_points" && pass "events - of a trace on stdin: the same lines" ||
    fail "events - of a trace on stdin: the same lines"
run "events of a trace with --eps" 2 "$HS" events "$TMP/cube8.trace" --eps 1e-3 &&
    expect "events --eps on a trace: says why" '"trace" in err'

# ---- demo and help ----------------------------------------------------------------------------

run "demo" 0 "$HS" demo &&
    expect "demo: readable text, then the JSON line" \
        'len(lines) > 3 and "face" in out and last["status"] == "ok" and last["vertices"] == 8'
# No arguments opens the viewer on the demo; with no display it says so in one sentence.
run "no arguments, no display: the viewer says so" 5 env -u DISPLAY -u WAYLAND_DISPLAY "$HS" &&
    expect "no display: one sentence naming hullscope render" \
        'err.count("\n") == 1 and "no display" in err and "hullscope render" in err and out == ""'
run "view FILE, no display" 5 env -u DISPLAY -u WAYLAND_DISPLAY "$HS" view "$DATA/cube8.xyz"
run "view --help" 0 "$HS" view --help &&
    expect "view --help: keys, breakpoints, exit codes" 'all(w in out for w in ["Space", "--break", "--camera", "Exit codes"])'
run "view --break nonsense" 2 "$HS" view --break nonsense &&
    expect "view --break: names the event types" '"merge" in err and "point:N" in err'
run "view --gen with FILE" 2 "$HS" view "$DATA/cube8.xyz" --gen ball
run "view --gen unknown" 2 "$HS" view --gen nosuchkind
run "view --camera bad" 2 "$HS" view --camera '{"zoom": 1}'
run "view --samples 3" 2 "$HS" view --samples 3 &&
    expect "view --samples: names the allowed counts" '"0, 2, 4 or 8" in err'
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
run "render --eps nan" 2 "$HS" render "$DATA/cube8.xyz" --eps nan --out "$TMP/nan.png"
run "view --eps inf" 2 "$HS" view "$DATA/cube8.xyz" --eps inf
run "--out with an unknown extension" 2 "$HS" hull "$DATA/cube8.xyz" --out "$TMP/x.stl"
[[ ! -e "$TMP/x.stl" ]] && pass "nothing written for x.stl" || fail "nothing written for x.stl"

# ---- unreadable or malformed input: exit 3 ----------------------------------------------------

run "missing file" 3 "$HS" hull "$TMP/no-such-file.xyz" &&
    expect "missing file: named" '"hullscope: " in err and "no-such-file.xyz" in err'
run "a directory" 3 "$HS" hull "$TMP" && expect "a directory: named, with the reason" 'err == "hullscope: '"$TMP"': cannot read: Is a directory\n"'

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
run "empty file" 3 "$HS" hull "$TMP/empty.xyz" && expect "empty file: says so" '"empty.xyz: the input is empty" in err'
run "events on a malformed file" 3 "$HS" events "$TMP/bad.xyz"
python3 -c 'import random, sys; r = random.Random(1); sys.stdout.buffer.write(bytes(r.randrange(256) for _ in range(2000)))' >"$TMP/random.bin"
run "binary junk" 3 "$HS" hull "$TMP/random.bin" &&
    expect "binary junk: file, line, the token shown printable" '"random.bin:1: " in err and "is not a number" in err and all(" " <= c <= "~" for c in err.strip())'

# ---- lower dimensions: reported, exit 0 -----------------------------------------------------

FILE=three.xyz points "0 0 0" "1 0 0" "0 1 0"
run "three points" 0 "$HS" hull "$TMP/three.xyz" --check &&
    expect "three points: a triangle, said in one sentence" \
        'last["affine_dimension"] == 2 and last["fallback"] == "polygon" and last["vertices"] == 3
         and last["faces"] == 2 and err.startswith("hullscope: ") and "coplanar" in err and err.count("\n") == 1'

FILE=flat.xyz points "0 0 0" "1 0 0" "0 1 0" "1 1 0" "0.5 0.5 0"
run "coplanar points" 0 "$HS" hull "$TMP/flat.xyz" --check --out "$TMP/flat.off" &&
    expect "coplanar: the square, its extents, one sentence" \
        'last["vertices"] == 4 and last["faces"] == 2 and last["edges"] == 4 and last["extents"][2] == 0
         and last["check"] == "passed" and "flat polygon of 4 vertices" in err'
python3 - "$TMP/flat.off" <<'EOF' && pass "coplanar: OFF has the polygon twice, back to back" || fail "coplanar: OFF has the polygon twice, back to back" "$(cat "$TMP/flat.off")"
import sys
t = [l for l in open(sys.argv[1]).read().split("\n") if l and not l.startswith("#")]
assert t[0] == "OFF" and t[1].split()[:2] == ["4", "2"], t[:2]
f0, f1 = t[6].split(), t[7].split()
assert f0[0] == f1[0] == "4", (f0, f1)
back = list(reversed(f1[1:]))
assert any(back[k:] + back[:k] == f0[1:] for k in range(4)), (f0, f1)
EOF
run "coplanar points, events" 0 "$HS" events "$TMP/flat.xyz" &&
    expect "coplanar events: a dimension event with the fall-back, then a 2-D run in edges" \
        'json.loads(lines[3])["type"] == "dimension" and json.loads(lines[3])["fallback"] == "polygon"
         and json.loads(lines[3])["dimension"] == 2 and len(json.loads(lines[4])["points"]) == 3
         and json.loads(lines[5])["type"] == "edges_created" and last["type"] == "done" and last["vertices"] == 4'

FILE=same.xyz points "1 2 3" "1 2 3" "1 2 3" "1 2 3" "1 2 3"
run "coincident points" 0 "$HS" hull "$TMP/same.xyz" &&
    expect "coincident: one vertex, said so" 'last["affine_dimension"] == 0 and last["vertices"] == 1 and "coincide" in err'

FILE=line.xyz points "0 0 0" "1 1 1" "2 2 2" "3 3 3" "4 4 4"
run "collinear points --check" 0 "$HS" hull "$TMP/line.xyz" --check &&
    expect "collinear: the two end points" \
        'last["affine_dimension"] == 1 and last["fallback"] == "segment" and last["vertices"] == 2
         and last["faces"] == 0 and "segment from point 0 to point 4" in err'
run "collinear events" 0 "$HS" events "$TMP/line.xyz" &&
    expect "collinear events: setup, search, dimension, the end points, the rest inside, finish, done" \
        'len(lines) == 8 and json.loads(lines[5])["status"] == "interior" and sorted(json.loads(lines[5])["points"]) == [1, 2, 3] and json.loads(lines[3])["fallback"] == "segment" and sorted(json.loads(lines[2])["points"][:2]) == [0, 4]
         and json.loads(lines[4])["status"] == "vertex" and sorted(json.loads(lines[4])["points"]) == [0, 4] and last["type"] == "done"'

FILE=none.xyz points "3" "0"
run "no points" 4 "$HS" hull "$TMP/none.xyz" && expect "no points: says so" '"no points" in err'

# ---- gen: reproducible inputs -----------------------------------------------------------------

GEN_KINDS="cube ball sphere gauss lattice cube-surface cylinder disc line clusters shell far inverted square disk circle"
run "gen --list" 0 "$HS" gen --list &&
    expect "gen --list: one line for each kind, saying what it makes" \
        'all(any(l.split()[:1] == [k] and len(l.split()) > 2 for l in lines) for k in "'"$GEN_KINDS"'".split())'
run "--help names gen" 0 "$HS" --help && expect "--help: gen" '"gen" in out'
run "gen --help" 0 "$HS" gen --help &&
    expect "gen --help lists its options" 'all(w in out for w in ["--n", "--seed", "--out", "--list", "--width", "Exit codes"])'

for kind in $GEN_KINDS; do
    case $kind in square | disk | circle) dim=2 ;; *) dim=3 ;; esac
    f="$TMP/gen-$kind.txt"
    run "gen $kind --out" 0 "$HS" gen "$kind" --n 300 --seed 5 --out "$f" || continue
    python3 - "$f" "$kind" "$dim" <<'EOF' && pass "gen $kind: qhull format, %.17g coordinates" ||
import sys
path, kind, dim = sys.argv[1], sys.argv[2], int(sys.argv[3])
lines = open(path).read().split("\n")
assert lines[0].split()[:4] == [str(dim), "hullscope", "gen", kind], lines[0]
count = int(lines[1])
assert lines[-1] == "" and len(lines) == count + 3, (count, len(lines))
assert 250 <= count <= 350, count  # about --n (exactly --n for the random kinds)
for line in lines[2:-1]:
    t = line.split(" ")
    assert len(t) == dim and all("%.17g" % float(x) == x for x in t), line
EOF
        fail "gen $kind: qhull format, %.17g coordinates" "$(head -c 300 "$f")"
    count=$(sed -n 2p "$f")
    case $kind in
    disc)
        run "hull of gen $kind: flat" 0 "$HS" hull "$f" --check &&
            expect "gen $kind: coplanar, a checked polygon" '"coplanar" in err and last["fallback"] == "polygon" and last["check"] == "passed"' ;;
    square | disk | circle)
        run "hull of gen $kind: 2-D" 0 "$HS" hull "$f" --check &&
            expect "gen $kind: a checked 2-D hull, nothing on stderr" 'last["dimension"] == 2 and last["fallback"] == "none" and last["check"] == "passed" and err == ""' ;;
    line)
        run "hull of gen $kind: collinear" 0 "$HS" hull "$f" --check &&
            expect "gen $kind: says collinear" '"collinear" in err and last["vertices"] == 2' ;;
    *)
        run "hull of gen $kind --check" 0 "$HS" hull "$f" --check &&
            expect "gen $kind: a checked hull of every point" \
                'last["status"] == "ok" and last["check"] == "passed" and last["points"] == '"$count" ;;
    esac
    # The same arguments on standard output: the same bytes. The command in the header makes
    # the same file again.
    "$HS" gen "$kind" --n 300 --seed 5 >"$TMP/gen-again" 2>/dev/null
    cmp -s "$f" "$TMP/gen-again" && pass "gen $kind: byte-identical again, on standard output" ||
        fail "gen $kind: byte-identical again, on standard output"
    read -r -a header <"$f"
    "$HS" "${header[@]:2}" >"$TMP/gen-header" 2>/dev/null
    cmp -s "$f" "$TMP/gen-header" && pass "gen $kind: the header's command remakes the file" ||
        fail "gen $kind: the header's command remakes the file" "header: ${header[*]}"
    case $kind in lattice | cylinder) continue ;; esac  # not random
    "$HS" gen "$kind" --n 300 --seed 6 >"$TMP/gen-other" 2>/dev/null
    [[ -s "$TMP/gen-other" ]] && ! cmp -s "$f" "$TMP/gen-other" && pass "gen $kind: another seed, other points" ||
        fail "gen $kind: another seed, other points"
done

run "gen ball --n 1000 --seed 7" 0 "$HS" gen ball --n 1000 --seed 7 &&
    expect "gen ball: header, count, 1000 points" \
        'lines[0] == "3 hullscope gen ball --n 1000 --seed 7" and lines[1] == "1000" and len(lines) == 1002'
run "gen defaults: --n 1000 --seed 1" 0 "$HS" gen cube &&
    expect "gen cube: the defaults in the header" 'lines[0] == "3 hullscope gen cube --n 1000 --seed 1" and len(lines) == 1002'
run "gen lattice --k 3" 0 "$HS" gen lattice --k 3 && expect "lattice --k 3: 27 points" 'lines[1] == "27"'
run "gen lattice --n 1000" 0 "$HS" gen lattice --n 1000 && expect "lattice --n 1000: k = 10" 'lines[1] == "1000"'
run "gen cylinder --rings 4 --per-ring 10" 0 "$HS" gen cylinder --rings 4 --per-ring 10 &&
    expect "cylinder 4 x 10: 40 points" 'lines[1] == "40"'
run "gen shell --width 0.25" 0 "$HS" gen shell --width 0.25 --n 500 &&
    expect "shell --width 0.25: radii within 1 +- 0.125" \
        'abs(max(abs(sum(float(x) ** 2 for x in l.split()) ** 0.5 - 1) for l in lines[2:]) - 0.125) < 0.01'
run "gen far --offset -5e9" 0 "$HS" gen far --offset -5e9 --n 200 &&
    expect "far --offset -5e9: around (-5e9, -5e9, -5e9)" \
        'all(abs(float(x) + 5e9) <= 1.001 for l in lines[2:] for x in l.split())'
run "gen clusters --spread 0 --centres 5" 0 "$HS" gen clusters --spread 0 --centres 5 --n 100 &&
    expect "clusters --spread 0: 5 distinct points" 'len(set(lines[2:])) == 5'

# inverted: small by default, and its run repairs an inverted face and merges coplanar faces.
run "gen inverted" 0 "$HS" gen inverted &&
    expect "gen inverted: 32 points unless --n" 'lines[0] == "3 hullscope gen inverted --n 32 --seed 1" and lines[1] == "32" and len(lines) == 34'
for seed in 1 2 3; do
    "$HS" gen inverted --seed $seed --out "$TMP/inverted-$seed.txt" 2>/dev/null
    run "events of gen inverted --seed $seed" 0 "$HS" events "$TMP/inverted-$seed.txt" &&
        expect "gen inverted --seed $seed: an inverted face repaired, a coplanar merge" \
            'any(json.loads(l).get("type") == "inverted_face" for l in lines)
             and any(json.loads(l).get("type") == "merge" and json.loads(l)["reason"] == "coplanar" for l in lines)
             and any(json.loads(l).get("type") == "merge" and json.loads(l)["reason"] == "inverted" for l in lines)'
    run "validate the hull of gen inverted --seed $seed" 0 "$HS" validate "$TMP/inverted-$seed.txt"
done

run "gen without KIND" 2 "$HS" gen && expect "gen without KIND: says so" '"KIND" in err and "--list" in err'
run "gen unknown kind" 2 "$HS" gen frob && expect "gen unknown kind: named" '"frob" in err'
run "gen --n 0" 2 "$HS" gen cube --n 0 --out "$TMP/gen-bad.txt" && expect "gen --n 0: says --n" '"--n" in err'
[[ ! -e "$TMP/gen-bad.txt" ]] && pass "gen: nothing written on bad usage" || fail "gen: nothing written on bad usage"
run "gen --n -3" 2 "$HS" gen cube --n -3
run "gen --n above 10^8" 2 "$HS" gen cube --n 100000001
run "gen --n abc" 2 "$HS" gen cube --n abc
run "gen --seed -1" 2 "$HS" gen cube --seed -1
run "gen --width -0.1" 2 "$HS" gen shell --width -0.1 && expect "gen --width: says --width" '"--width" in err'
run "gen --width nan" 2 "$HS" gen shell --width nan
run "gen --width inf" 2 "$HS" gen shell --width inf
run "gen --offset inf" 2 "$HS" gen far --offset inf
run "gen --spread nan" 2 "$HS" gen clusters --spread nan
run "gen --width for another kind" 2 "$HS" gen cube --width 0.1 &&
    expect "gen --width for cube: says whose option it is" '"shell" in err'
run "gen --k 0" 2 "$HS" gen lattice --k 0
run "gen --k above 10^8 points" 2 "$HS" gen lattice --k 1000
run "gen cylinder above 10^8 points" 2 "$HS" gen cylinder --rings 100000 --per-ring 10000
run "gen unknown option" 2 "$HS" gen cube --frob
run "gen --out into a missing folder" 1 "$HS" gen cube --out "$TMP/no-such-dir/pts.txt" &&
    expect "gen --out: the file named" '"no-such-dir/pts.txt" in err'
if [[ -w /dev/full ]]; then
    run "gen --out /dev/full" 1 "$HS" gen cube --out /dev/full && expect "gen /dev/full: named" '"/dev/full" in err'
fi

# ---- a failed --check still says what it found and writes the hull --------------------------------

"$HS" gen cube --n 300 --seed 1 --out "$TMP/cube300.txt" >/dev/null 2>&1
# A tolerance below the rounding of the planes (derived: 2e-15): a merged face's vertex ends
# 4.4e-16 off its plane at iteration 10, over the validator's limit of 4e-16.
run "hull --check --eps 1e-16 fails" 1 "$HS" hull "$TMP/cube300.txt" --check --eps 1e-16 --out "$TMP/broken.off" &&
    expect "failed --check: its JSON line with the finding" \
        'last["check"] == "failed" and last["check_iteration"] == 10 and last["check_findings"][0]["invariant"] == "flat"
         and "off the plane of face" in last["check_findings"][0]["detail"] and last["vertices"] > 0' &&
    expect "failed --check: the same finding on stderr" '"check failed at iteration 10: flat: vertex of point" in err'
[[ -s "$TMP/broken.off" ]] && head -1 "$TMP/broken.off" | grep -q '^OFF' && pass "failed --check: --out still written" ||
    fail "failed --check: --out still written"

# ---- every change of the tolerance said ------------------------------------------------------------

python3 -c '
import random
r = random.Random(3)
for i in range(200):
    print(r.uniform(-1, 1), r.uniform(-1, 1) * 1.5e-15, r.uniform(-1, 1) * 1.5e-15)' >"$TMP/needle.xyz"
run "a needle within a few tolerances of a line" 0 "$HS" hull "$TMP/needle.xyz" &&
    expect "needle: the raised tolerance in the line and the sentence" \
        'last["fallback"] == "segment" and last["tolerance_raised_from"] < last["tolerance"]
         and "the tolerance was raised from" in err and "give --eps" in err'
run "the needle with --eps: nothing raised" 0 "$HS" hull "$TMP/needle.xyz" --eps 1e-15 &&
    expect "needle --eps: no tolerance_raised_from" '"tolerance_raised_from" not in last and "raised" not in err'

# ---- one number syntax for every option and reader ----------------------------------------------

FILE=origin.xyz points "0 0 0"
run "hull of one point at the origin" 0 "$HS" hull "$TMP/origin.xyz" &&
    expect "one point: tolerance +0, not -0" '"\"tolerance\":0.0," in out and "-0" not in err'
run "--eps 1e-320 (a subnormal)" 0 "$HS" hull "$DATA/cube8.xyz" --eps 1e-320 && expect "--eps 1e-320 kept" 'last["tolerance"] == 1e-320'
run "--eps +0.5" 0 "$HS" hull "$DATA/cube8.xyz" --eps +0.5 && expect "--eps +0.5" 'last["tolerance"] == 0.5'
for bad in 0x10 "1 " 1e400 inf nan -1 "" 1,5; do
    run "--eps '$bad' refused" 2 "$HS" hull "$DATA/cube8.xyz" --eps "$bad" && expect "--eps '$bad': named" '"--eps" in err'
done
run "--repeat 0x3 refused" 2 "$HS" hull "$DATA/cube8.xyz" --repeat 0x3
run "--repeat 1e1 is ten" 0 "$HS" hull "$DATA/cube8.xyz" --repeat 1e1
run "gen --seed 0x5 refused" 2 "$HS" gen ball --seed 0x5 && expect "gen --seed 0x5: named" '"--seed" in err'
run "gen --seed 2^64-1" 0 "$HS" gen ball --n 4 --seed 18446744073709551615
run "render --tiles 0x4 refused" 2 "$HS" render "$DATA/cube8.xyz" --sheet --tiles 0x4 --out "$TMP/x.png"
run "view --n 0x10 refused" 2 "$HS" view --n 0x10 && expect "view --n: named" '"--n" in err'
FILE=hexpoint.xyz points "0x10 0 0" "1 0 0" "0 1 0" "0 0 1"
run "a hexadecimal coordinate refused" 3 "$HS" hull "$TMP/hexpoint.xyz" && expect "hex coordinate: line 1" '"hexpoint.xyz:1:" in err and "0x10" in err'

FILE=emptyfield.csv points "0,,0,,0" "1,0,0" "0,1,0" "0,0,1"
run "a CSV with an empty field" 3 "$HS" hull "$TMP/emptyfield.csv" && expect "empty field: line 1, said" '"emptyfield.csv:1: an empty field" in err'
FILE=nannormal.xyz points "0 0 0 nan 0 1" "1 0 0 0 0 1" "0 1 0 0 0 1" "0 0 1 0 0 1"
run "a nan normal" 3 "$HS" hull "$TMP/nannormal.xyz" && expect "nan normal: refused" '"nannormal.xyz:1: normal component 1 is '"'nan'"': not finite" in err'
printf 'OFF\n4 9223372036854775807 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n' >"$TMP/huge.off"
run "OFF counts past 2^63" 3 "$HS" hull "$TMP/huge.off" && expect "OFF counts: no negative line count" '"more than 9223372036854775806 lines" in err and "-9" not in err'

# ---- output that can be trusted: whole files or none, every write error said ----------------------

"$HS" gen sphere --n 5000 --seed 3 --out "$TMP/w.txt" >/dev/null 2>&1
"$HS" trace "$TMP/w.txt" --out "$TMP/w.trace" >/dev/null 2>&1
# write_cmd KIND OUT: the command that writes OUT, one per writer.
write_cmd() {
    case $1 in
    off | obj | json) echo "$HS" hull "$TMP/w.txt" --out "$2" ;;
    gen) echo "$HS" gen ball --n 20000 --out "$2" ;;
    trace) echo "$HS" trace "$TMP/w.txt" --out "$2" ;;
    png) echo "$HS" render "$TMP/w.trace" --size 900x900 --out "$2" ;;
    sheet) echo "$HS" render "$TMP/w.trace" --sheet --tiles 4 --size 900x900 --out "$2" ;;
    gif) echo "$HS" render "$TMP/w.trace" --steps 0:6 --animate "$2" --size 900x900 ;;
    esac
}
ext_of() { case $1 in off | obj | json | trace | png | gif) echo "$1" ;; gen) echo txt ;; sheet) echo png ;; esac; }
# no_partial NAME DIR: nothing under DIR but what was there before (no target, no temporary).
no_partial() {
    local left
    left=$(ls -A "$2")
    [[ -z "$left" ]] && pass "$1: no file left" || fail "$1: no file left" "found: $left"
}
mkdir -p "$TMP/limit" "$TMP/keep"
for kind in off obj json gen trace png sheet gif; do
    ext=$(ext_of $kind)
    # A file-size limit (the kernel refuses writes past 16 KiB) stands in for a full disk anywhere.
    run "$kind: write past a 16 KiB limit" 1 bash -c 'trap "" XFSZ; ulimit -f 16; exec "$@"' _ $(write_cmd $kind "$TMP/limit/out.$ext") &&
        expect "$kind: the limit's reason" '"File too large" in err and "out.'$ext'" in err'
    no_partial "$kind over the limit" "$TMP/limit"
    # An earlier file of that name survives a failed write, byte for byte.
    printf 'earlier\n' >"$TMP/keep/out.$ext"
    run "$kind: a failed write over an earlier file" 1 bash -c 'trap "" XFSZ; ulimit -f 16; exec "$@"' _ $(write_cmd $kind "$TMP/keep/out.$ext")
    [[ "$(cat "$TMP/keep/out.$ext")" == earlier && $(ls -A "$TMP/keep" | wc -l) -eq 1 ]] &&
        pass "$kind: the earlier file kept" || fail "$kind: the earlier file kept" "$(ls -A "$TMP/keep")"
    rm -f "$TMP/keep/out.$ext"
    if [[ -w /dev/full ]]; then
        # Through a link with the writer's extension: a device is written in place, not replaced.
        ln -sf /dev/full "$TMP/full.$ext"
        run "$kind: --out /dev/full" 1 $(write_cmd $kind "$TMP/full.$ext") &&
            expect "$kind /dev/full: the system's reason" '"No space left on device" in err and "full.'$ext'" in err'
        [[ -L "$TMP/full.$ext" ]] && pass "$kind: the link to /dev/full kept" || fail "$kind: the link to /dev/full kept"
        rm -f "$TMP/full.$ext"
    fi
    mkdir -p "$TMP/dir.$ext"
    run "$kind: --out a folder named like a file" 1 $(write_cmd $kind "$TMP/dir.$ext") &&
        expect "$kind: a folder, said" '"Is a directory" in err'
    rmdir "$TMP/dir.$ext"
    run "$kind: --out below a file" 1 $(write_cmd $kind "$TMP/w.txt/out.$ext") &&
        expect "$kind: below a file, said" '"Not a directory" in err'
    run "$kind: --out into a missing folder" 1 $(write_cmd $kind "$TMP/missing/out.$ext") &&
        expect "$kind: a missing folder, said" '"No such file or directory" in err'
done
# A real full filesystem where one can be mounted (root, and a kernel that lets us).
if mkdir -p "$TMP/full" && mount -t tmpfs -o size=64k tmpfs "$TMP/full" 2>/dev/null; then
    for kind in obj gen trace png gif; do
        ext=$(ext_of $kind)
        run "$kind: a full 64 KiB tmpfs" 1 $(write_cmd $kind "$TMP/full/out.$ext") &&
            expect "$kind on a full tmpfs: the reason" '"No space left on device" in err'
        no_partial "$kind on a full tmpfs" "$TMP/full"
    done
    umount "$TMP/full"
else
    echo "skip a full tmpfs: cannot mount one here (the file-size limit above covers the same path)"
fi
# Standard output: flushed and checked at exit by every command.
if [[ -w /dev/full ]]; then
    for args in "hull $TMP/w.txt" "events $TMP/w.txt" "events $TMP/w.trace" "demo" "gen ball" \
                "trace $TMP/w.txt --out $TMP/t.trace" "render $TMP/w.trace --size 64x64 --out $TMP/t.png" "hull --help"; do
        # shellcheck disable=SC2086
        run "$args >/dev/full" 1 bash -c 'exec "$@" >/dev/full' _ "$HS" $args && expect "$args >/dev/full: said once" \
            'err.count("cannot write standard output: No space left on device") == 1'
    done
fi

# ---- trace: a run recorded for replay (src/cli/trace_command.cpp) -----------------------------

run "trace cube8.xyz --out" 0 "$HS" trace "$DATA/cube8.xyz" --out "$TMP/cube8.trace" &&
    expect "trace: one JSON line, the cube's counts, events, bytes" \
        'len(lines) == 1 and last["status"] == "ok" and (last["vertices"], last["faces"], last["edges"]) == (8, 6, 12)
         and last["events"] > 3 and last["out"].endswith("cube8.trace") and last["ms"] >= 0
         and __import__("os").path.getsize(last["out"]) == last["bytes"]'
python3 - "$TMP/cube8.trace" <<'EOF' && pass "cube8.trace: magic, version 4, 3-D, no vertex limit, 12 points" || fail "cube8.trace: magic, version 4, 3-D, no vertex limit, 12 points"
import struct, sys
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"HSTRACE\x1a", b[:8]
assert struct.unpack_from("<II", b, 8) == (4, 3)
assert struct.unpack_from("<I", b, 24)[0] == 0
n = struct.unpack_from("<I", b, 28)[0]
assert struct.unpack_from("<Q", b, 32 + n)[0] == 12
EOF
# Version 3 (no vertex limit in the header) is still read.
run "events of a format-3 trace" 0 "$HS" events "$DATA/cube8_format3.trace" &&
    cmp -s "$TMP/out" <("$HS" events "$DATA/cube8.xyz") && pass "format-3 trace: the events of its points" ||
    fail "format-3 trace: the events of its points"
run "trace again" 0 "$HS" trace "$DATA/cube8.xyz" --out "$TMP/cube8-again.trace"
cmp -s "$TMP/cube8.trace" "$TMP/cube8-again.trace" && pass "trace: byte-identical twice" || fail "trace: byte-identical twice"
run "trace - (stdin)" 0 "$HS" trace - --out "$TMP/stdin.trace" <"$DATA/cube8.xyz"
cmp -s "$TMP/cube8.trace" "$TMP/stdin.trace" && pass "trace: the same from standard input" ||
    fail "trace: the same from standard input"
run "trace of a trace" 0 "$HS" trace "$TMP/cube8.trace" --out "$TMP/retraced.trace"
cmp -s "$TMP/cube8.trace" "$TMP/retraced.trace" && pass "trace of a trace: built again, the same bytes" ||
    fail "trace of a trace: built again, the same bytes"
run "trace - of a trace on standard input" 0 "$HS" trace - --out "$TMP/stdin-retraced.trace" <"$TMP/cube8.trace"
cmp -s "$TMP/cube8.trace" "$TMP/stdin-retraced.trace" && pass "trace - of a trace: the same bytes" ||
    fail "trace - of a trace: the same bytes"
# Every command that takes a run takes a trace, from a file or standard input.
run "hull of a trace" 0 "$HS" hull "$TMP/cube8.trace" &&
    expect "hull of a trace: the cube" '(last["points"], last["vertices"], last["faces"]) == (12, 8, 6)'
run "hull - of a trace" 0 "$HS" hull - <"$TMP/cube8.trace" && expect "hull - of a trace: the cube" 'last["vertices"] == 8'
run "hull --check of a trace" 0 "$HS" hull "$TMP/cube8.trace" --check && expect "hull --check of a trace: passed" 'last["check"] == "passed"'
run "events - of a trace" 0 "$HS" events - <"$TMP/cube8.trace" && expect "events - of a trace: ends with done" 'json.loads(lines[-1])["type"] == "done"'
run "trace --eps 0.001" 0 "$HS" trace "$DATA/cube8.xyz" --eps 0.001 --out "$TMP/eps.trace" &&
    expect "trace --eps is the tolerance" 'last["tolerance"] == 0.001'
run "trace of the --eps trace keeps its tolerance" 0 "$HS" trace "$TMP/eps.trace" --out "$TMP/eps2.trace" &&
    expect "re-traced: tolerance 0.001" 'last["tolerance"] == 0.001'
run "hull of the --eps trace keeps its tolerance" 0 "$HS" hull "$TMP/eps.trace" && expect "hull: the trace's tolerance" 'last["tolerance"] == 0.001'
run "hull --eps over a trace's tolerance" 0 "$HS" hull "$TMP/eps.trace" --eps 0.5 && expect "hull --eps: 0.5" 'last["tolerance"] == 0.5'
run "trace --help" 0 "$HS" trace --help &&
    expect "trace --help: options and exit codes" 'all(w in out for w in ["--out", "--eps", "Exit codes", "trace"])'
run "--help names trace" 0 "$HS" --help && expect "--help: trace" '"trace" in out'

run "trace without --out" 2 "$HS" trace "$DATA/cube8.xyz"
run "trace without FILE" 2 "$HS" trace --out "$TMP/x.trace"
run "trace --eps -1" 2 "$HS" trace "$DATA/cube8.xyz" --eps -1 --out "$TMP/x.trace"
run "trace --eps nan" 2 "$HS" trace "$DATA/cube8.xyz" --eps nan --out "$TMP/x.trace"
[[ ! -e "$TMP/x.trace" ]] && pass "trace: nothing written on bad usage" || fail "trace: nothing written on bad usage"

run "trace of a missing file" 3 "$HS" trace "$TMP/no-such-file.xyz" --out "$TMP/x.trace" &&
    expect "trace, missing file: named" '"hullscope: " in err and "no-such-file.xyz" in err'
run "trace of a malformed file" 3 "$HS" trace "$TMP/bad.xyz" --out "$TMP/x.trace" &&
    expect "trace, malformed: line and token" '"bad.xyz:4:" in err and "1.2.3" in err'
head -c 100 "$TMP/cube8.trace" >"$TMP/cut.trace"
run "trace of a truncated trace" 3 "$HS" trace "$TMP/cut.trace" --out "$TMP/x.trace" &&
    expect "truncated trace: file, byte offset, truncated" '"cut.trace: byte " in err and "truncated" in err'
python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[60] ^= 1; open(sys.argv[2], "wb").write(b)' \
    "$TMP/cube8.trace" "$TMP/flipped.trace"
run "trace of a corrupted trace" 3 "$HS" trace "$TMP/flipped.trace" --out "$TMP/x.trace" &&
    expect "corrupted trace: says so" '"flipped.trace: byte " in err and ("checksum" in err or "out of range" in err or "not" in err)'
python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[8] = 9; open(sys.argv[2], "wb").write(b)' \
    "$TMP/cube8.trace" "$TMP/v9.trace"
run "trace of a version-9 trace" 3 "$HS" trace "$TMP/v9.trace" --out "$TMP/x.trace" &&
    expect "version 9: unsupported" '"v9.trace: byte 8: unsupported trace format version 9" in err'
[[ ! -e "$TMP/x.trace" ]] && pass "trace: nothing written for bad input" || fail "trace: nothing written for bad input"
run "trace --out into a missing folder" 1 "$HS" trace "$DATA/cube8.xyz" --out "$TMP/no-such-dir/run.trace" &&
    expect "trace --out: the file named" '"no-such-dir/run.trace" in err'

# ---- greedy hulls: --max-vertices K (issue 20) ----------------------------------------------

"$HS" gen ball --n 3000 --seed 4 --out "$TMP/ball3k.txt" >/dev/null 2>&1
run "hull --max-vertices 24" 0 "$HS" hull "$TMP/ball3k.txt" --max-vertices 24 &&
    expect "greedy: 24 vertices, the stop, the points left out and the farthest of them" \
        'last["vertices"] == 24 and last["stop"] == "vertex_limit" and last["outside_points"] > 0
         and last["max_error"] > 0 and 0 <= last["max_error_point"] < 3000'
run "hull --max-vertices 24 --check" 0 "$HS" hull "$TMP/ball3k.txt" --max-vertices 24 --check &&
    expect "greedy --check: passed" 'last["check"] == "passed"'
run "hull --max-vertices 100000: the full hull" 0 "$HS" hull "$TMP/ball3k.txt" --max-vertices 100000 &&
    expect "a limit above the hull's size: complete, no stop key" '"stop" not in last and "outside_points" not in last'
for k in 3 0 -1 x 4.5; do
    run "hull --max-vertices $k" 2 "$HS" hull "$TMP/ball3k.txt" --max-vertices "$k" &&
        expect "--max-vertices $k: a hull has at least 4 vertices" '"--max-vertices" in err and "at least 4 vertices" in err'
done
run "events --max-vertices 24" 0 "$HS" events "$TMP/ball3k.txt" --max-vertices 24 &&
    expect "greedy stream: the limit in the header, points left outside before done" \
        'json.loads(lines[0])["max_vertices"] == 24
         and json.loads(lines[-2]).get("status") == "outside" and json.loads(lines[-1])["vertices"] == 24'
cp "$TMP/out" "$TMP/greedy.jsonl"
run "check of a greedy stream" 0 "$HS" check "$TMP/greedy.jsonl" && expect "greedy stream: passed" 'last["check"] == "passed"'
# A point said to be left outside while it lies inside the hull is a finding.
python3 - "$TMP/greedy.jsonl" "$TMP/greedy-bad.jsonl" <<'EOF'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
left = json.loads(lines[-2])
inside = next(p for l in lines[1:] for e in [json.loads(l)] if e.get("status") == "interior" for p in e["points"])
left["points"].append(inside)
left["faces"].append(left["faces"][0])
lines[-2] = json.dumps(left)
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
EOF
run "check: an interior point claimed left outside" 1 "$HS" check "$TMP/greedy-bad.jsonl" &&
    expect "named: left outside but below its face" '"left outside" in err and "below its plane" in err'
run "trace --max-vertices 24" 0 "$HS" trace "$TMP/ball3k.txt" --max-vertices 24 --out "$TMP/greedy.trace"
run "hull of a greedy trace keeps its limit" 0 "$HS" hull "$TMP/greedy.trace" && expect "greedy trace: 24 vertices" 'last["vertices"] == 24'
run "hull --max-vertices over a trace's" 0 "$HS" hull "$TMP/greedy.trace" --max-vertices 10 && expect "10 vertices" 'last["vertices"] == 10'
run "events of a greedy trace" 0 "$HS" events "$TMP/greedy.trace" &&
    cmp -s "$TMP/out" "$TMP/greedy.jsonl" && pass "greedy trace: the events of the greedy stream" ||
    fail "greedy trace: the events of the greedy stream"
run "events --max-vertices of a trace" 2 "$HS" events "$TMP/greedy.trace" --max-vertices 8 &&
    expect "events --max-vertices on a trace: says why" '"--max-vertices" in err and "trace" in err'
run "render --final of a greedy run" 0 "$HS" render "$TMP/ball3k.txt" --max-vertices 24 --final --out "$TMP/greedy.png"
run "render --sheet of a greedy run: its hulls at 8, 16 and 24 vertices" 0 \
    "$HS" render "$TMP/greedy.trace" --sheet --out "$TMP/greedy-sheet.png" && expect "the sheet ends at done" 'last["event"] == "done"'

# ---- the compact hull, queries and the seed's properties (issue 20) --------------------------

run "hull --compact --out x.hull" 0 "$HS" hull "$TMP/ball3k.txt" --max-vertices 40 --compact --out "$TMP/g40.hull" &&
    expect "--compact: 8-bit indices, smaller than 32-bit, and the file written" \
        'last["compact_index_bytes"] == 1 and last["compact_bytes"] < last["bytes_with_32_bit_indices"]
         and __import__("os").path.getsize("'"$TMP/g40.hull"'") == last["compact_bytes"] + 40'
run "query a .hull: a point inside, one outside, a ray through, one past" 0 \
    "$HS" query "$TMP/g40.hull" --point 0,0,0 --point 2,0,0 --ray -3,0,0,1,0,0 --ray 3,3,3,1,0,0 &&
    expect "query answers in order" \
        '[json.loads(l).get("side", json.loads(l).get("hit")) for l in lines] == ["inside", "outside", True, False]
         and json.loads(lines[2])["enter"] < 3 < json.loads(lines[2])["exit"] and json.loads(lines[2])["enter_point"][0] < 0'
cp "$TMP/out" "$TMP/answers-compact"
run "query the points it came from, built again, --compact" 0 \
    "$HS" query "$TMP/ball3k.txt" --max-vertices 40 --compact --point 0,0,0 --point 2,0,0 --ray -3,0,0,1,0,0 --ray 3,3,3,1,0,0
cmp -s "$TMP/out" "$TMP/answers-compact" && pass "query: the same answers from the file and the build" ||
    fail "query: the same answers from the file and the build"
printf '0 0 0\n2 0 0\n' >"$TMP/qpoints.txt"
printf '# rays\n-3 0 0 1 0 0\n3,3,3,1,0,0\n' >"$TMP/qrays.txt"
run "query --points --rays" 0 "$HS" query "$TMP/g40.hull" --points "$TMP/qpoints.txt" --rays "$TMP/qrays.txt"
cmp -s "$TMP/out" "$TMP/answers-compact" && pass "query files: the same answers" || fail "query files: the same answers"
printf '1 2 3 4 5\n' >"$TMP/badrays.txt"
run "query --rays, five numbers" 3 "$HS" query "$TMP/g40.hull" --rays "$TMP/badrays.txt" &&
    expect "a bad ray line: file:line" '"badrays.txt:1: a ray is six numbers" in err and out == ""'
run "query --point 1,2" 2 "$HS" query "$TMP/g40.hull" --point 1,2 && expect "names --point" '"--point must be three" in err'
run "query --ray nan" 2 "$HS" query "$TMP/g40.hull" --ray 0,0,0,nan,0,0
run "query without a question" 2 "$HS" query "$TMP/g40.hull" && expect "says what to give" '"--point" in err and "--rays" in err'
head -c 100 "$TMP/g40.hull" >"$TMP/cut.hull"
run "query a truncated .hull" 3 "$HS" query "$TMP/cut.hull" --point 0,0,0 &&
    expect "truncated .hull: byte offset" '"cut.hull: byte " in err and "truncated" in err'
run "query a segment: no faces" 4 "$HS" query <(printf '0 0 0\n1 1 1\n2 2 2\n') --point 0,0,0 &&
    expect "a segment: no faces, said" '"no faces" in err and "segment" in err'
run "validate a .hull" 0 "$HS" validate "$TMP/g40.hull" &&
    expect "validate: passed, every property" 'last["validate"] == "passed" and last["source"] == "compact" and last["rays"] == 1000'
"$HS" hull "$TMP/ball3k.txt" --out "$TMP/ball.off" >/dev/null 2>&1
run "validate an OFF hull" 0 "$HS" validate "$TMP/ball.off" --rays 300 &&
    expect "validate OFF: its polygons" 'last["source"] == "polygons" and last["rays"] == 300'
python3 - "$TMP/ball.off" "$TMP/flipped.off" <<'EOF'
import sys
lines = open(sys.argv[1]).read().splitlines()
nv = int(lines[1].split()[0])
face = lines[2 + nv].split()
lines[2 + nv] = " ".join([face[0]] + face[1:][::-1])
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
EOF
run "validate an OFF with a face turned inside out" 1 "$HS" validate "$TMP/flipped.off" &&
    expect "named: not closed, the normal inwards" \
        'last["validate"] == "failed" and {"closed", "outward"} <= {f["property"] for f in last["findings"]} and "face 0" in err'
run "validate --help" 0 "$HS" validate --help && expect "validate --help: the properties" 'all(w in out for w in ["closed", "behind", "rays", "outward", "apart"])'
run "hull --out x.hull of a segment" 1 "$HS" hull <(printf '0 0 0\n1 1 1\n2 2 2\n') --out "$TMP/seg.hull" &&
    expect "no faces: said" '"no faces" in err'
[[ ! -e "$TMP/seg.hull" ]] && pass "no .hull left for a segment" || fail "no .hull left for a segment"

# ---- diff: two runs compared step by step (issue 17) ----------------------------------------

"$HS" gen lattice -n 512 --out "$TMP/lat.txt" >/dev/null 2>&1
run "diff A alone: built again, the same run" 0 "$HS" diff "$TMP/ball3k.txt" --json &&
    expect "diff: agree, every event compared" \
        'last["agree"] and last["divergence"] is None and last["compared_events"] == last["a"]["events"] == last["b"]["events"]
         and last["hulls"]["same"]'
run "diff a point file and its own trace" 0 "$HS" trace "$TMP/ball3k.txt" --out "$TMP/ball3k.trace"
run "diff FILE TRACE" 0 "$HS" diff "$TMP/ball3k.txt" "$TMP/ball3k.trace" && expect "diff FILE TRACE: in words" '"The runs agree" in out'
run "diff a shuffled lattice: parts at the simplex" 1 "$HS" diff "$TMP/lat.txt" --order shuffle 7 --json &&
    expect "diff --order shuffle: the step, what, the same hull" \
        'not last["agree"] and last["divergence"]["what"] == "simplex_search" and last["divergence"]["step_a"] == 2
         and last["hulls"]["same"] and last["a"]["vertices"] == 8'
run "diff --order shuffle, in words" 1 "$HS" diff "$TMP/lat.txt" --order shuffle 7 &&
    expect "diff in words: the step and the same hull" \
        '"The runs part at step 2 of A (setup)" in out and "The final hulls have the same 8 vertices" in out'
run "diff --max-vertices 20" 1 "$HS" diff "$TMP/ball3k.txt" --max-vertices 20 --json &&
    expect "diff greedy: another extreme point, vertices of A only, outside" \
        'last["divergence"]["what"] == "extreme_point" and last["b"]["vertices"] == 20 and last["hulls"]["only_in_a"]
         and all(v["distance"] > 0 for v in last["hulls"]["only_in_a"]) and not last["hulls"]["only_in_b"]'
run "diff --scale 1000 --offset 1e3" 0 "$HS" diff "$TMP/ball3k.txt" --scale 1000 --offset 1e3
run "diff --vs-qhull" 0 "$HS" diff "$TMP/ball3k.txt" --vs-qhull --json &&
    expect "diff --vs-qhull: the same vertices as Qhull" \
        'last["agree"] and last["vertices_hullscope"] == last["vertices_qhull"] > 50 and last["only_in_qhull"] == []'
python3 - "$TMP/ball3k.txt" "$TMP/ball3k-moved.txt" <<'EOF2'
import sys
lines = open(sys.argv[1]).read().splitlines()
lines[2 + 10] = "5 0 0"  # point 10, after the qhull-style header
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
EOF2
run "diff two files, one point moved out" 1 "$HS" diff "$TMP/ball3k.txt" "$TMP/ball3k-moved.txt" --json &&
    expect "diff: the moved point is B's only, far outside A's hull" \
        'last["unmapped_points"] == 1 and [v["point"] for v in last["hulls"]["only_in_b"]] == [10]
         and last["hulls"]["only_in_b"][0]["point_a"] == -1 and last["hulls"]["only_in_b"][0]["distance"] > 3.9'
"$HS" events "$TMP/ball3k.txt" >"$TMP/ball3k.jsonl" 2>/dev/null
python3 - "$TMP/ball3k.jsonl" "$TMP/mine.jsonl" <<'EOF2'
import json, sys
out = []
for line in open(sys.argv[1]):
    j = json.loads(line)
    if "hullscope_stream" in j:
        j["writer"] = "mine 0.1"
    elif j.get("type") in ("simplex_search", "extreme_point", "visible_faces", "horizon", "points_moved"):
        continue
    out.append(json.dumps(j))
open(sys.argv[2], "w").write("\n".join(out) + "\n")
EOF2
run "diff against another program's sparser stream" 0 "$HS" diff "$TMP/ball3k.txt" "$TMP/mine.jsonl" &&
    expect "diff: the types it lacks left out, named" \
        '"Left out, used by one run only: " in out and "extreme_point" in out and "The runs agree" in out
         and "The final hulls have the same" in out'
run "diff A B with --order" 2 "$HS" diff "$TMP/ball3k.txt" "$TMP/ball3k.trace" --order reverse &&
    expect "diff: changes make B from A" '"give A alone" in err'
run "diff --order sideways" 2 "$HS" diff "$TMP/ball3k.txt" --order sideways && expect "names --order" '"--order takes" in err'
run "diff --order shuffle x" 2 "$HS" diff "$TMP/ball3k.txt" --order shuffle x && expect "names the seed" '"seed" in err'
run "diff --scale 0" 2 "$HS" diff "$TMP/ball3k.txt" --scale 0
run "diff --vs-qhull --eps" 2 "$HS" diff "$TMP/ball3k.txt" --vs-qhull --eps 1e-9
run "diff a missing file" 3 "$HS" diff "$TMP/nothing.txt" && expect "diff: the file named" '"nothing.txt" in err'
run "diff --help" 0 "$HS" diff --help && expect "diff --help: the changes and exit codes" \
    'all(w in out for w in ["--order", "--scale", "--vs-qhull", "diff(1)", "Exit codes"])'

# ---- render: frames to PNG with no display (src/cli/render_command.cpp) --------------------------

png_ok() { python3 -c 'import sys; d = open(sys.argv[1], "rb").read(24); sys.exit(0 if d[:8] == b"\x89PNG\r\n\x1a\n" and int.from_bytes(d[16:20], "big") == int(sys.argv[2]) and int.from_bytes(d[20:24], "big") == int(sys.argv[3]) else 1)' "$@"; }
run "render --help" 0 "$HS" render --help &&
    expect "render --help: options and exit codes" 'all(w in out for w in ["--step", "--event", "--steps", "--sheet", "--camera", "Exit codes"])'
run "render, no display" 0 env -u DISPLAY -u WAYLAND_DISPLAY "$HS" render "$DATA/cube8.xyz" --size 320x200 --out "$TMP/shot.png" &&
    expect "render: one JSON line" 'last["out"].endswith("shot.png") and last["width"] == 320 and last["event"] == "done" and last["step"] == last["steps"] - 1 and last["renderer"] != ""'
png_ok "$TMP/shot.png" 320 200 && pass "render: a 320x200 PNG" || fail "render: a 320x200 PNG"
"$HS" render "$DATA/cube8.xyz" --size 320x200 --out "$TMP/again.png" >/dev/null 2>&1
cmp -s "$TMP/shot.png" "$TMP/again.png" && pass "render: same arguments, same bytes" || fail "render: same arguments, same bytes"
run "render --event horizon:1" 0 "$HS" render "$DATA/cube8.xyz" --event horizon:1 --size 320x200 --out "$TMP/h.png" &&
    expect "render --event: the step after the event" 'last["event"] == "horizon"'
run "render --steps 0:2" 0 "$HS" render "$DATA/cube8.xyz" --steps 0:2 --size 160x100 --out "$TMP/s.png" &&
    expect "render --steps: a file a step" 'len(lines) == 3 and [json.loads(l)["step"] for l in lines] == [0, 1, 2]'
[[ -e "$TMP/s-00.png" && -e "$TMP/s-02.png" ]] && pass "render --steps: numbered files" || fail "render --steps: numbered files" "$(ls "$TMP")"
run "render --sheet" 0 "$HS" render "$DATA/cube8.xyz" --sheet --tiles 4 --size 400x300 --out "$TMP/sheet.png"
png_ok "$TMP/sheet.png" 400 300 && pass "render --sheet: one 400x300 PNG" || fail "render --sheet: one 400x300 PNG"
run "render --camera" 0 "$HS" render "$DATA/cube8.xyz" --camera '{"yaw": 30, "pitch": 60}' --size 160x100 --out "$TMP/c.png"
"$HS" render "$DATA/cube8.xyz" --size 160x100 --out "$TMP/c-default.png" >/dev/null 2>&1
"$HS" render "$DATA/cube8.xyz" --camera '{}' --size 160x100 --out "$TMP/c-empty.png" >/dev/null 2>&1
! cmp -s "$TMP/c.png" "$TMP/c-default.png" && pass "render --camera: another view than the default" ||
    fail "render --camera: another view than the default"
cmp -s "$TMP/c-empty.png" "$TMP/c-default.png" && pass "render --camera {}: the default view" ||
    fail "render --camera {}: the default view"
run "render --event past the run" 2 "$HS" render "$DATA/cube8.xyz" --event merge:999 --out "$TMP/x.png" &&
    expect "render --event past the run: says how many" '"the run has" in err'
run "render --step past the run" 2 "$HS" render "$DATA/cube8.xyz" --step 99999 --out "$TMP/x.png"
run "render --size 10x10" 2 "$HS" render "$DATA/cube8.xyz" --size 10x10 --out "$TMP/x.png"
run "render --camera with an unknown field" 2 "$HS" render "$DATA/cube8.xyz" --camera '{"zoom": 2}' --out "$TMP/x.png" &&
    expect "render --camera: names the field" '"zoom" in err'
run "render --step with --event" 2 "$HS" render "$DATA/cube8.xyz" --step 1 --event horizon:1 --out "$TMP/x.png"
[[ ! -e "$TMP/x.png" ]] && pass "render: nothing written on bad usage" || fail "render: nothing written on bad usage"
run "render of a missing file" 3 "$HS" render "$TMP/no-such-file.xyz" --out "$TMP/x.png"
run "render --out into a missing folder" 1 "$HS" render "$DATA/cube8.xyz" --size 64x64 --out "$TMP/no-such-dir/x.png" &&
    expect "render --out: the file named" '"no-such-dir/x.png" in err'

# ---- render --animate: a step range as one animated GIF (issue 16) ----------------------------
"$HS" trace "$DATA/cube8.txt" --out "$TMP/cube8.trace" >/dev/null 2>&1
run "render --steps 8:17 --animate" 0 "$HS" render "$TMP/cube8.trace" --steps 8:17 --animate "$TMP/a.gif" --fps 5 --size 320x200 &&
    expect "--animate: ten frames, their steps, the size, the bytes" \
        'last["frames"] == 10 and last["first_step"] == 8 and last["last_step"] == 17 and last["width"] == 320
         and last["bytes"] == __import__("os").path.getsize("'"$TMP/a.gif"'") and len(lines) == 1'
head -c 6 "$TMP/a.gif" | grep -q GIF89a && pass "--animate: a GIF89a file" || fail "--animate: a GIF89a file"
if command -v identify >/dev/null; then
    frames=$(identify -format '%T %wx%h\n' "$TMP/a.gif" 2>/dev/null | sort | uniq -c | tr -s ' ')
    [[ "$frames" == " 10 20 320x200" ]] && pass "--animate: 10 frames of 320x200, 20 hundredths of a second each" ||
        fail "--animate: the frames are '$frames'"
    run "render --step 12, the same frame as a PNG" 0 "$HS" render "$TMP/cube8.trace" --step 12 --size 320x200 --out "$TMP/a12.png"
    convert "$TMP/a.gif[4]" "$TMP/a12-from-gif.png" 2>/dev/null
    d=$(compare -metric AE -fuzz 12% "$TMP/a12.png" "$TMP/a12-from-gif.png" null: 2>&1 | cut -d' ' -f1)
    [[ "$d" =~ ^[0-9]+$ ]] && ((d < 640)) && pass "--animate: frame 5 is step 12's picture within 256 colours ($d of 64000 pixels)" ||
        fail "--animate: frame 5 differs from step 12's picture in '$d' pixels"
fi
run "render --animate without --steps" 2 "$HS" render "$TMP/cube8.trace" --animate "$TMP/b.gif" &&
    expect "--animate needs --steps: said" '"--animate takes --steps A:B" in err'
run "render --fps 0" 2 "$HS" render "$TMP/cube8.trace" --steps 0:3 --animate "$TMP/b.gif" --fps 0
run "render --fps without --animate" 2 "$HS" render "$TMP/cube8.trace" --steps 0:3 --fps 4
[[ ! -e "$TMP/b.gif" ]] && pass "--animate refused: no file" || fail "--animate refused: no file"

# ---- render at extreme scales and cameras (issue 14): never a crash, bad cameras refused -------

"$HS" gen cube --n 300 --seed 3 --out "$TMP/c300.txt" >/dev/null 2>&1
scaled() {  # scaled FACTOR OUT: the cube's points times FACTOR
    python3 -c 'import sys; f = float(sys.argv[1]); l = open(sys.argv[2]).read().split("\n")
print(l[0]); print(l[1]); [print(" ".join(repr(float(v) * f) for v in x.split())) for x in l[2:] if x.strip()]' "$1" "$TMP/c300.txt" >"$2"
}
for f in 5e18 1e19 1e-39 1e60; do
    scaled "$f" "$TMP/s$f.txt"
    run "render of a cube scaled by $f" 0 "$HS" render "$TMP/s$f.txt" --event horizon:1 --size 200x120 --out "$TMP/x.png"
    run "render --sheet of a cube scaled by $f" 0 "$HS" render "$TMP/s$f.txt" --sheet --tiles 4 --size 200x120 --out "$TMP/x.png"
done
scaled 1e20 "$TMP/s1e20.txt"
"$HS" trace "$TMP/s1e20.txt" --out "$TMP/s1e20.trace" >/dev/null 2>&1
run "render of a trace of points at 1e20" 0 "$HS" render "$TMP/s1e20.trace" --event horizon:1 --size 200x120 --out "$TMP/x.png"
for cam in '{"yaw": 1e39}:yaw' '{"distance": 1e39}:distance' '{"distance": 1e-40}:distance' \
           '{"target": [1e39, 0, 0]}:target' '{"shift": [1e39, 0]}:shift' \
           '{"orthographic": true, "ortho_height": 1e-40}:ortho_height'; do
    run "render --camera ${cam%:*}" 2 "$HS" render "$TMP/c300.txt" --event horizon:1 --camera "${cam%:*}" --size 200x120 --out "$TMP/x.png" &&
        expect "render --camera ${cam%:*}: names '${cam##*:}'" "\"'${cam##*:}'\" in err"
    run "render --final --camera ${cam%:*}" 2 "$HS" render "$TMP/c300.txt" --camera "${cam%:*}" --size 200x120 --out "$TMP/x.png"
done
run "view --camera with a yaw of 1e39" 2 "$HS" view "$TMP/c300.txt" --camera '{"yaw": 1e39}' &&
    expect "view --camera: names 'yaw'" "\"'yaw'\" in err"
run "render --camera at the extreme point, 1e-9 from it" 0 "$HS" render "$TMP/c300.txt" --event horizon:1 --size 200x120 --out "$TMP/x.png" \
    --camera "$(python3 -c 'import json, subprocess, sys
ev = [json.loads(l) for l in subprocess.run([sys.argv[1], "events", sys.argv[2]], capture_output=True, text=True).stdout.splitlines()]
p = next(e["point"] for e in ev if e.get("type") == "extreme_point")
pts = [list(map(float, l.split())) for l in open(sys.argv[2]).read().split("\n")[2:] if l.strip()]
lo = [min(q[i] for q in pts) for i in range(3)]; hi = [max(q[i] for q in pts) for i in range(3)]
print(json.dumps({"target": [pts[p][i] - (lo[i] / 2 + hi[i] / 2) for i in range(3)], "distance": 1e-9}))' "$HS" "$TMP/c300.txt")"

# ---- render for CI: stable colours, captions to order, --compare against a golden ---------------

BALL="$DATA/../golden/inputs/ball200.txt"
# Step 50 only sorts 8 points (points_moved): the faces keep their colours, so the view right
# of the caption and legend changes in a few points' pixels, not in every face's.
"$HS" render "$BALL" --step 49 --out "$TMP/st31.png" >/dev/null 2>&1
"$HS" render "$BALL" --step 50 --out "$TMP/st32.png" >/dev/null 2>&1
n=$(compare -metric AE -fuzz 2% "$TMP/st31.png[860x720+420+0]" "$TMP/st32.png[860x720+420+0]" null: 2>&1 | cut -d' ' -f1)
[[ "$n" =~ ^[0-9]+$ && $n -lt 1000 ]] && pass "render: one more step recolours no face ($n pixels differ)" ||
    fail "render: one more step recolours no face" "differing pixels: $n"
run "render --event with a misspelt type" 2 "$HS" render "$BALL" --event horizn:1 --out "$TMP/x.png" &&
    expect "misspelt --event: the valid types named" '"horizn" in err and "not an event type" in err and "horizon, merge" in err'
"$HS" trace "$BALL" --out "$TMP/ball.trace" >/dev/null 2>&1
"$HS" render "$BALL" --event horizon:3 --caption-name ball --out "$TMP/golden.png" >/dev/null 2>&1
run "render --compare: the same step from the trace, the same name" 0 "$HS" render - --event horizon:3 --caption-name ball \
    --out "$TMP/from-trace.png" --compare "$TMP/golden.png" <"$TMP/ball.trace" &&
    expect "--compare: matches, nothing differs" 'last["compare"]["matches"] is True and last["compare"]["differing_pixels"] == 0'
run "render --compare: another caption differs" 1 "$HS" render "$BALL" --event horizon:3 --caption-name a-much-longer-name-than-ball.txt \
    --out "$TMP/other.png" --compare "$TMP/golden.png" --diff "$TMP/diff.png" &&
    expect "--compare mismatch: the share said, the diff written" \
        'last["compare"]["matches"] is False and 0 < last["compare"]["share"] < 0.01 and "allowed 0.2%" in err
         and "differences in" in err and __import__("os").path.getsize(last["compare"]["diff"]) > 0'
run "render --compare --threshold 5%: within it" 0 "$HS" render "$BALL" --event horizon:3 --caption-name a-much-longer-name-than-ball.txt \
    --out "$TMP/other.png" --compare "$TMP/golden.png" --threshold 5%
run "render --threshold 120%" 2 "$HS" render "$BALL" --compare "$TMP/golden.png" --threshold 120% --out "$TMP/x.png"
run "render --diff without --compare" 2 "$HS" render "$BALL" --diff "$TMP/d.png" --out "$TMP/x.png"
run "render --compare with a missing golden" 3 "$HS" render "$BALL" --compare "$TMP/none.png" --out "$TMP/x.png" &&
    expect "missing golden: named" '"none.png" in err'
run "render --compare of another size" 1 "$HS" render "$BALL" --event horizon:3 --size 640x360 --compare "$TMP/golden.png" --out "$TMP/small.png" &&
    expect "another size: said" '"640x360" in err and "1280x720" in err'
"$HS" render "$BALL" --no-caption --out "$TMP/nocap.png" >/dev/null 2>&1
"$HS" render "$BALL" --out "$TMP/cap.png" >/dev/null 2>&1
n=$(compare -metric AE "$TMP/nocap.png[400x90+0+0]" "$TMP/cap.png[400x90+0+0]" null: 2>&1 | cut -d' ' -f1)
[[ "$n" =~ ^[0-9]+$ && $n -gt 2000 ]] && pass "render --no-caption: the caption's corner is empty ($n pixels)" ||
    fail "render --no-caption: the caption's corner is empty" "differing pixels: $n"
# --notes: a line of plain words under the caption (warm text, rgb 255 226 150); --text-scale
# draws the caption larger: its title's panel reaches farther right.
warm() { convert "$1" -fuzz 6% -fill black +opaque 'rgb(255,226,150)' -fill white -opaque 'rgb(255,226,150)' \
    -format '%[fx:round(mean*w*h)]' info: 2>/dev/null; }
run "render --notes" 0 "$HS" render "$BALL" --event horizon:3 --notes --out "$TMP/notes.png"
n=$(warm "$TMP/notes.png"); m=$(warm "$TMP/cap.png")
[[ "$n" =~ ^[0-9]+$ && "$m" =~ ^[0-9]+$ && $n -gt 60 && $m -lt 10 ]] && pass "render --notes: the notes are drawn ($n pixels, $m without)" ||
    fail "render --notes: the notes are drawn" "notes' pixels: $n with, $m without"
run "render --text-scale 2" 0 "$HS" render "$BALL" --text-scale 2 --out "$TMP/big.png"
n=$(compare -metric AE "$TMP/big.png[300x200+400+0]" "$TMP/cap.png[300x200+400+0]" null: 2>&1 | cut -d' ' -f1)
[[ "$n" =~ ^[0-9]+$ && $n -gt 3000 ]] && pass "render --text-scale 2: the caption reaches farther ($n pixels differ)" ||
    fail "render --text-scale 2: the caption reaches farther" "differing pixels: $n"
run "render --text-scale 5" 2 "$HS" render "$BALL" --text-scale 5 --out "$TMP/x.png" &&
    expect "--text-scale 5: the range said" '"1 to 4" in err'

# ---- the talk's stages: goldens shared with test_render, and the words in a frame ---------------

GOLDEN="$DATA/../golden"
run "render the simplex search's stages: as the golden" 0 "$HS" render "$GOLDEN/inputs/ball200.txt" --event simplex_search:1 \
    --size 800x450 --out "$TMP/simplex.png" --compare "$GOLDEN/simplex_stages.png" &&
    expect "simplex stages: the points numbered with their distances" \
        'last["compare"]["matches"] and "1" in last["labels"] and any(l.startswith("3: ") and l.endswith("off the line") for l in last["labels"])
         and any(l.startswith("4: ") and l.endswith("off the plane") for l in last["labels"]) and any(l.startswith("pair ") for l in last["labels"])'
run "render gen inverted's inverted-face test: as the golden" 0 "$HS" render "$GOLDEN/inputs/inverted32.txt" --event inverted_face:1 \
    --size 800x450 --out "$TMP/inverted.png" --compare "$GOLDEN/inverted_face_test.png" &&
    expect "inverted-face test: the reference point's label says the test, the neighbour is named" \
        'any(l.startswith("reference point") and ("inverted" in l or "flat" in l) for l in last["labels"])
         and any("which it goes into" in l for l in last["legend"])'
run "render a 2-D run's visible edge" 0 "$HS" render "$GOLDEN/inputs/square100.txt" --event visible_edges:1 --size 800x450 --out "$TMP/edge.png" &&
    expect "2-D caption and legend: edges, never faces" \
        'any("1 edge sees the extreme point" in l for l in last["caption"]) and "edges that see EP" in last["legend"]
         and not any("face" in w for w in last["caption"] + last["legend"] + last["labels"])'
run "render a 2-D run's extreme point" 0 "$HS" render "$GOLDEN/inputs/square100.txt" --event extreme_point:1 --size 800x450 --out "$TMP/ep.png" &&
    expect "2-D extreme point: not yet a vertex (the triangle's 3), its distance from the edge" \
        '"vertex  3" in last["legend"] and any(l.startswith("EP ") and " from edge " in l for l in last["labels"])
         and any(l.startswith("iteration 1") and l.endswith("3 vertices") for l in last["caption"])'

# ---- edit: a hull edited by a script -----------------------------------------------------------

printf '%s\n' '# grow the cube, then take things away' 'add 2 0 0' 'add 0.1 0.1 0.1   # inside' 'remove 12' \
    'remove 0' 'move 1 1.5 -1 -1' 'merge more.xyz' >"$TMP/edits.txt"
printf '%s\n' '0 0 3' '0 0 0.5' >"$TMP/more.xyz"
run "edit cube8.xyz --script" 0 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/edits.txt" --out "$TMP/edited.off" \
    --trace "$TMP/edited.trace" &&
    expect "edit: the line counts the edits and what they cost" \
        'last["edits"] == 6 and last["status"] == "ok" and last["bookkeeping"] >= 1 and last["incremental"] >= 2
         and last["rebuild"] >= 1 and last["points"] == 12 + 2 - 2 + 2 and last["events"] > 0'
run "edit: the hull written is a valid hull" 0 "$HS" validate "$TMP/edited.off" &&
    expect "edited.off passes validate" 'last["validate"] == "passed"'
run "edit: its trace passes check" 0 "$HS" check "$TMP/edited.trace" && expect "edit trace: passed" 'last["check"] == "passed"'
run "edit: split writes both pieces" 0 "$HS" edit "$DATA/cube8.xyz" --script <(printf 'split 0 0 1 0.25\n') --out "$TMP/piece.obj" &&
    expect "split: two pieces, each a box" 'len(last["pieces"]) == 2 and all(p["vertices"] == 8 for p in last["pieces"])'
[[ -s "$TMP/piece-0.obj" && -s "$TMP/piece-1.obj" ]] && pass "split: piece-0.obj and piece-1.obj written" ||
    fail "split: piece files missing"
run "edit: split with --trace" 0 "$HS" edit "$DATA/cube8.xyz" --script <(printf 'split 1 1 1 0.5\n') --trace "$TMP/cut.trace" &&
    expect "split --trace: each piece names its trace" \
        'len(last["pieces"]) == 2 and [p["trace"] for p in last["pieces"]] == ["'"$TMP"'/cut-0.trace", "'"$TMP"'/cut-1.trace"]'
run "edit: a piece's trace passes check" 0 "$HS" check "$TMP/cut-1.trace" &&
    expect "cut-1.trace: passed" 'last["check"] == "passed"'
run "edit: fracture 4 7" 0 "$HS" edit "$DATA/cube8.xyz" --script <(printf 'fracture 4 7\n') --out "$TMP/cell.off" &&
    expect "fracture: four cells" 'len(last["pieces"]) == 4'
[[ -s "$TMP/cell-3.off" ]] && pass "fracture: cell-3.off written" || fail "fracture: cell-3.off missing"
edit_bad() {  # edit_bad NAME LINE_TEXT EXPECTED_IN_ERR
    printf '%s\n' 'remove 11' "$2" >"$TMP/bad_edits.txt"
    run "edit: $1" 3 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/bad_edits.txt" --out "$TMP/bad_edit.off" &&
        expect "edit: $1 names FILE:LINE" "'bad_edits.txt:2:' in err and $3 and not __import__('os').path.exists('$TMP/bad_edit.off')"
}
edit_bad "unknown edit" 'grow 1 2 3' '"unknown edit" in err'
edit_bad "too few numbers" 'add 1 2' '"takes X Y Z" in err'
edit_bad "not a number" 'add 1 2 0x10' '"0x10" in err'
edit_bad "a bad id" 'remove -3' '"not a point id" in err'
edit_bad "an unknown id" 'remove 99' '"no point 99" in err'
edit_bad "a removed id" 'move 11 0 0 0' '"no point 11" in err'
edit_bad "a zero normal" 'split 0 0 0 1' '"normal is zero" in err'
edit_bad "a merge file missing" 'merge nowhere.xyz' '"nowhere.xyz" in err'
"$HS" hull "$DATA/cube8.xyz" --out "$TMP/cube8.hull" >/dev/null
printf '%s\n' 'add 3 3 3' >"$TMP/grow.txt"
run "edit: grow a cube to merge" 0 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/grow.txt" --out "$TMP/grown.hull" &&
    expect "grown: 7 corners and the new point" 'last["vertices"] == 8'
printf '%s\n' 'merge grown.hull' >"$TMP/merge_hull.txt"
run "edit: merge a .hull" 0 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/merge_hull.txt" &&
    expect "merge a .hull: its 8 vertices merged, one corner hidden" 'last["points"] == 20 and last["vertices"] == 8'
head -c 40 "$TMP/grown.hull" >"$TMP/cut.hull"
printf '%s\n' 'merge cut.hull' >"$TMP/merge_cut.txt"
run "edit: a truncated .hull to merge" 3 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/merge_cut.txt" &&
    expect "truncated .hull: FILE:LINE and the file" '"merge_cut.txt:1:" in err and "cut.hull" in err'
printf 'split 0 0 1 0\nadd 1 1 1\n' >"$TMP/bad_edits.txt"
run "edit: nothing after a split" 3 "$HS" edit "$DATA/cube8.xyz" --script "$TMP/bad_edits.txt" &&
    expect "edit: after a split, refused" '"bad_edits.txt:2:" in err and "follow a split" in err'
run "edit: --help documents the script" 0 "$HS" edit --help &&
    expect "edit --help: the edits and the pieces' names" '"move ID X Y Z" in out and "pieces-0.off" in out'

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
