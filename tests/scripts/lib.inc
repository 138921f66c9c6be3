# Shared by the test scripts: paths, a scratch folder, and the PASS/FAIL
# protocol of tests/run.sh.
ROOT=$(pwd)
RENDRIB="$ROOT/$BIN/rendrib"
SLC="$ROOT/$BIN/slc"
IMGTOOL="$ROOT/$BUILD/testtools/imgtool"
SCENES="$ROOT/tests/scenes"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# expect_checks N: the script makes N checks (PASS or FAIL lines, its own and
# those of the tools it runs); tests/run.sh fails it when the count differs
expect_checks() { echo "CHECKS $1"; }
pass() { echo "PASS $1"; }
fail() { echo "FAIL $1"; shift; for l in "$@"; do echo "  $l"; done; }
# skip NAME WHY: a check this machine cannot make (counted as skipped)
skip() { echo "SKIP $1: $2"; }
# render SCENE [ARGS...]: render a scene of tests/scenes in $TMP; stderr in $TMP/err
render() {
    scene=$1; shift
    (cd "$TMP" && "$RENDRIB" "$@" "$SCENES/$scene" 2>"$TMP/err")
}
# stat FILE FIELD [rect]: one figure of "imgtool stats"; nothing (and a
# message on stderr) when imgtool prints no such field
stat() {
    f=$1; field=$2; shift 2
    "$IMGTOOL" stats "$TMP/$f" "$@" | awk -v k="$field" '{for (i = 1; i < NF; i++) if ($i == k) { print $(i + 1); found = 1 } }
        END { if (!found) print "stat: imgtool stats prints no \"" k "\"" > "/dev/stderr" }'
}
