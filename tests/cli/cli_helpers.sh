# What the shell tests share (sourced by test_cli.sh and test_reduce.sh with their arguments,
# HULLSCOPE and DATA_DIR; by tests/naive_hull/test_naive_hull.sh with
# HULLSCOPE_HELPERS_NO_ARGS=1, which reads its own): HS and DATA from the command line, TMP a
# scratch folder removed at exit, and the helpers below. Each script ends with:
# echo "$passed passed, $failed failed".
if [[ -z "${HULLSCOPE_HELPERS_NO_ARGS:-}" ]]; then
    if [[ $# -ne 2 ]]; then
        echo "usage: $0 HULLSCOPE DATA_DIR" >&2
        exit 2
    fi
    HS=$1
    DATA=$2
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/hullscope_$(basename "$0" .sh).XXXXXX")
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
