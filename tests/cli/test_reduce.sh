#!/usr/bin/env bash
# `hullscope reduce` run as a user would: the fuzzer's open case and planted failures reduced,
# each result checked on its own terms (it fails, and without any one point it passes, asked of
# the predicate afresh, here), the refusals, the output formats, ids, interrupts and timeouts.
# Usage: test_reduce.sh PATH/TO/hullscope TESTS/DATA/DIR
set -u

# HS, DATA, TMP; pass, fail, run NAME EXPECTED_EXIT CMD..., expect NAME PYTHON_CONDITION
source "$(dirname "$0")/cli_helpers.sh"
# The candidates' folders go here, so that the test can see that none is left behind.
export TMPDIR=$TMP/tmpdir
mkdir -p "$TMPDIR"

NEEDLE=$DATA/open/needle_duplicates_1e17.txt

# without FILE I OUT: a qhull-format FILE without its point I (0-based), comments dropped.
without() {
    awk -v skip="$2" 'NR == 1 { print $1; next } NR == 2 { print $1 - 1; next } { sub(/#.*/, "") } NR - 3 != skip' "$1" >"$3"
}
count_of() { sed -n 2p "$1"; }

# one_minimal NAME FILE PREDICATE...: FILE fails PREDICATE (a command that exits non-zero on a
# failing file, given as its last argument), and FILE without any one point passes it.
one_minimal() {
    local name=$1 file=$2
    shift 2
    local n i bad=""
    n=$(count_of "$file")
    "$@" "$file" >/dev/null 2>&1 && bad="the result itself passes;"
    for ((i = 0; i < n; i++)); do
        without "$file" "$i" "$TMP/smaller.txt"
        "$@" "$TMP/smaller.txt" >/dev/null 2>&1 || bad="$bad still fails without point $i;"
    done
    [[ -z $bad ]] && pass "$name: fails, and passes without any one of its $n points" || fail "$name" "$bad"
}

# ---- the fuzzer's open case -------------------------------------------------------------------

if "$HS" hull "$NEEDLE" --check >/dev/null 2>&1; then
    echo "skip $NEEDLE passes --check now (the open case is fixed): its reductions did not run"
else
    run "reduce the open needle case --invalid" 0 "$HS" reduce "$NEEDLE" --invalid --out "$TMP/needle_min.txt" &&
        expect "needle: fewer points, the summary line" \
            'len(lines) == 1 and last["points_before"] == 71 and 2 <= last["points_after"] < 71
             and len(last["ids"]) == last["points_after"] and last["predicate"] == "invalid"
             and last["runs"] > 0 and last["seconds"] >= 0 and last["digits_after"] < last["digits_before"]
             and last["out"].endswith("needle_min.txt") and "still fail" in err'
    one_minimal "needle: 1-minimal for hull --check" "$TMP/needle_min.txt" "$HS" hull --check
    run "needle: the result fails hull --check" 1 "$HS" hull "$TMP/needle_min.txt" --check

    "$HS" reduce "$NEEDLE" --invalid --out "$TMP/needle_again.txt" >/dev/null 2>&1
    cmp -s "$TMP/needle_min.txt" "$TMP/needle_again.txt" && pass "needle: the same input, the same result" ||
        fail "needle: the same input, the same result"

    run "needle --invalid outside --keep-ids" 0 "$HS" reduce "$NEEDLE" --invalid outside --keep-ids --out "$TMP/ids.txt"
    python3 - "$TMP/out" "$TMP/ids.txt" <<'EOF' && pass "--keep-ids: one '# id N' a point, the summary's ids" || fail "--keep-ids: one '# id N' a point, the summary's ids"
import json, sys
summary = json.loads(open(sys.argv[1]).read().splitlines()[-1])
body = open(sys.argv[2]).read().splitlines()[2:]
ids = [int(line.split("# id ")[1]) for line in body]
sys.exit(0 if ids == summary["ids"] and len(ids) == summary["points_after"] and all(0 <= i < 71 for i in ids) else 1)
EOF
    run "--keep-ids: the result still reads, and still fails" 1 "$HS" hull "$TMP/ids.txt" --check

    run "needle from standard input" 0 "$HS" reduce - --invalid --out "$TMP/stdin_min.txt" <"$NEEDLE"
    cmp -s "$TMP/needle_min.txt" "$TMP/stdin_min.txt" && pass "stdin: the same result as the file" ||
        fail "stdin: the same result as the file"
    "$HS" trace "$NEEDLE" --out "$TMP/needle.trace" >/dev/null 2>&1
    run "needle from its trace" 0 "$HS" reduce "$TMP/needle.trace" --invalid --out "$TMP/trace_min.txt"
    cmp -s "$TMP/needle_min.txt" "$TMP/trace_min.txt" && pass "trace: the same result as the point file" ||
        fail "trace: the same result as the point file"

    run "needle as OFF" 0 "$HS" reduce "$NEEDLE" --invalid --out "$TMP/needle_min.off" &&
        run "the OFF result reads and fails" 1 "$HS" hull "$TMP/needle_min.off" --check
    [[ $(head -1 "$TMP/needle_min.off") == OFF ]] && pass "--out .off writes OFF" || fail "--out .off writes OFF"

    qhull_differs() { "$HS" reduce "$1" --vertices-differ-from-qhull --out "$TMP/q_probe.txt" >/dev/null 2>&1; [[ $? -eq 2 ]]; }
    if qhull_differs "$NEEDLE" && ! qhull_differs "$TMP/needle_min.txt"; then
        run "the needle's minimum --vertices-differ-from-qhull" 0 "$HS" reduce "$TMP/needle_min.txt" \
            --vertices-differ-from-qhull --out "$TMP/q_min.txt" &&
            expect "Qhull: the finding says which vertex" '"vertex of" in err and last["points_after"] >= 4'
    fi
fi

# ---- planted failures, through --test ---------------------------------------------------------

"$HS" gen ball --n 200 --seed 3 --out "$TMP/ball.txt"
A=$(sed -n 20p "$TMP/ball.txt")   # point 17
B=$(sed -n 126p "$TMP/ball.txt")  # point 123
cat >"$TMP/pair.sh" <<EOF
#!/bin/sh
# Fails (exit 1) when points 17 and 123 of ball.txt are both in the file, compared as numbers.
awk -v a="$A" -v b="$B" 'BEGIN { split(a, pa, " "); split(b, pb, " ") }
    FNR > 2 && NF >= 3 { if (\$1 == pa[1] && \$2 == pa[2] && \$3 == pa[3]) fa = 1
                         if (\$1 == pb[1] && \$2 == pb[2] && \$3 == pb[3]) fb = 1 }
    END { exit (fa && fb) ? 1 : 0 }' "\$1"
EOF
chmod +x "$TMP/pair.sh"
run "reduce --test: two planted points" 0 "$HS" reduce "$TMP/ball.txt" --test "$TMP/pair.sh {}" --keep-ids --out "$TMP/pair_min.txt" &&
    expect "pair: exactly the two, by id" 'last["ids"] == [17, 123] and last["points_after"] == 2 and last["timeouts"] == 0'
one_minimal "pair: 1-minimal" "$TMP/pair_min.txt" "$TMP/pair.sh"

# Four points on the plane x + y + z = 1 (dyadic, so the determinant is exactly 0) among 20
# random ones, as points 2, 9, 13 and 21.
"$HS" gen ball --n 20 --seed 5 | python3 -c '
import sys
rows = sys.stdin.read().splitlines()[2:]
for at, p in [(2, "0.5 0.25 0.25"), (9, "0.25 0.5 0.25"), (13, "0.125 0.125 0.75"), (21, "0.625 0.25 0.125")]:
    rows.insert(at, p)
print("3\n%d\n%s" % (len(rows), "\n".join(rows)))' >"$TMP/coplanar.txt"
cat >"$TMP/coplanar.sh" <<'EOF'
#!/bin/sh
# Fails (exit 1) when any four of the points are coplanar (the determinant exactly 0).
awk 'BEGIN { n = 0 } FNR > 2 && NF >= 3 { x[n] = $1; y[n] = $2; z[n] = $3; n++ }
    END { for (a = 0; a < n; a++) for (b = a + 1; b < n; b++) for (c = b + 1; c < n; c++) for (d = c + 1; d < n; d++) {
              ux = x[b] - x[a]; uy = y[b] - y[a]; uz = z[b] - z[a]; vx = x[c] - x[a]; vy = y[c] - y[a]; vz = z[c] - z[a]
              wx = x[d] - x[a]; wy = y[d] - y[a]; wz = z[d] - z[a]
              if (ux * (vy * wz - vz * wy) - uy * (vx * wz - vz * wx) + uz * (vx * wy - vy * wx) == 0) exit 1 }
          exit 0 }' "$1"
EOF
chmod +x "$TMP/coplanar.sh"
run "coplanar.txt: the planted four fail the script" 1 "$TMP/coplanar.sh" "$TMP/coplanar.txt"
run "reduce --test: four coplanar points" 0 "$HS" reduce "$TMP/coplanar.txt" --test "$TMP/coplanar.sh {}" --out "$TMP/coplanar_min.txt" &&
    expect "coplanar: the planted four" 'last["ids"] == [2, 9, 13, 21] and last["points_after"] == 4'
one_minimal "coplanar: 1-minimal" "$TMP/coplanar_min.txt" "$TMP/coplanar.sh"

run "--test --format off: the candidates are OFF" 0 "$HS" reduce "$TMP/ball.txt" --format off \
    --test "head -1 {} | grep -qx OFF && $TMP/pair.sh {}" --out "$TMP/pair_min.off"
[[ $(head -1 "$TMP/pair_min.off") == OFF ]] && pass "--format off: MIN is OFF too" || fail "--format off: MIN is OFF too"

# ---- refusals -----------------------------------------------------------------------------------

run "an input that does not fail" 2 "$HS" reduce "$TMP/ball.txt" --invalid --out "$TMP/none.txt" &&
    expect "does not fail: said, nothing written" '"does not fail" in err and "hull --check" in err and out == ""'
[[ ! -e "$TMP/none.txt" ]] && pass "refused: no MIN" || fail "refused: no MIN"
run "Qhull agrees on a ball" 2 "$HS" reduce "$TMP/ball.txt" --vertices-differ-from-qhull --out "$TMP/none.txt" &&
    expect "Qhull agrees: said" '"agree" in err'
run "--invalid bogus" 2 "$HS" reduce "$TMP/ball.txt" --invalid bogus --out "$TMP/none.txt" &&
    expect "--invalid bogus: lists the invariants" '"bogus" in err and "outside" in err and "flat" in err and "euler" in err'
run "--invalid IN (taken as the name)" 2 "$HS" reduce --invalid "$TMP/ball.txt" --out "$TMP/none.txt" &&
    expect "--invalid IN: the hint" '"put --invalid after IN" in err'
run "no predicate" 2 "$HS" reduce "$TMP/ball.txt" --out "$TMP/none.txt" && expect "no predicate: names them" '"--test" in err'
run "two predicates" 2 "$HS" reduce "$TMP/ball.txt" --invalid --status failed --out "$TMP/none.txt"
run "--status ok" 2 "$HS" reduce "$TMP/ball.txt" --status ok --out "$TMP/none.txt"
run "--test without {}" 2 "$HS" reduce "$TMP/ball.txt" --test "false" --out "$TMP/none.txt" && expect "{}: said" '"{}" in err'
run "--timeout without --test" 2 "$HS" reduce "$TMP/ball.txt" --invalid --timeout 3 --out "$TMP/none.txt"
run "--timeout 0" 2 "$HS" reduce "$TMP/ball.txt" --test "false {}" --timeout 0 --out "$TMP/none.txt"
run "a command the shell cannot find" 2 "$HS" reduce "$TMP/ball.txt" --test "hullscope-no-such-tool {}" --out "$TMP/none.txt" &&
    expect "not found: the shell's own words" '"could not run" in err and "not found" in err'
start=$(date +%s)
run "an input whose run times out" 2 "$HS" reduce "$TMP/ball.txt" --test "sleep 20; false {}" --timeout 0.5 --out "$TMP/none.txt" &&
    expect "timed out: counts as passing, said" '"--timeout 0.5" in err and "passing" in err'
(($(date +%s) - start < 10)) && pass "timed out: killed, not waited for" || fail "timed out: killed, not waited for"
run "--out x.off --format ply" 2 "$HS" reduce "$TMP/ball.txt" --invalid --format ply --out "$TMP/x.off"
run "--format xyz" 2 "$HS" reduce "$TMP/ball.txt" --invalid --format xyz --out "$TMP/none.txt"
"$HS" gen disk --n 30 --out "$TMP/disc.txt"
run "a 2-D input to .off" 2 "$HS" reduce "$TMP/disc.txt" --test "false {}" --out "$TMP/disc.off" &&
    expect "2-D: the qhull format only" '"2-D" in err'
run "--out -" 2 "$HS" reduce "$TMP/ball.txt" --invalid --out -
run "a missing input" 3 "$HS" reduce "$TMP/no-such.txt" --invalid --out "$TMP/none.txt"
run "--out into a missing folder: refused before reducing" 1 "$HS" reduce "$TMP/ball.txt" --test "$TMP/pair.sh {}" \
    --out "$TMP/no-such-dir/min.txt" && expect "missing folder: named" '"no-such-dir" in err and out == ""'

# ---- 2-D, interrupts, what is left behind -------------------------------------------------------

cat >"$TMP/near_origin.sh" <<'EOF'
#!/bin/sh
# Fails when two points lie within 0.5 of the origin (2-D: x y a line).
awk 'FNR > 2 && $1 * $1 + $2 * $2 < 0.25 { k++ } END { exit k >= 2 ? 1 : 0 }' "$1"
EOF
chmod +x "$TMP/near_origin.sh"
run "a 2-D input" 0 "$HS" reduce "$TMP/disc.txt" --test "$TMP/near_origin.sh {}" --out "$TMP/disc_min.txt" &&
    expect "2-D: two points" 'last["points_after"] == 2'
[[ $(head -1 "$TMP/disc_min.txt") == 2 && $(awk 'NR > 2 { print NF }' "$TMP/disc_min.txt" | sort -u) == 2 ]] &&
    pass "2-D: written as 2-D" || fail "2-D: written as 2-D" "$(cat "$TMP/disc_min.txt")"

"$HS" reduce "$TMP/ball.txt" --test "sleep 0.1; $TMP/pair.sh {}" --out "$TMP/interrupted.txt" >"$TMP/out" 2>"$TMP/err" &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
code=$?
[[ $code -eq 1 ]] && pass "interrupted: exit 1" || fail "interrupted: exit $code, expected 1" "$(cat "$TMP/err")"
expect "interrupted: the best so far, said" 'last["interrupted"] == True and last["points_after"] <= 200 and "interrupted" in err'
[[ $(count_of "$TMP/interrupted.txt") -ge 2 ]] && "$HS" hull "$TMP/interrupted.txt" >/dev/null 2>&1 &&
    pass "interrupted: MIN written, and reads" || fail "interrupted: MIN written, and reads"
leftover=$(ls -A "$TMPDIR")
[[ -z $leftover ]] && pass "no candidate folder left behind" || fail "no candidate folder left behind" "$leftover"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
