#!/usr/bin/env bash
# valgrind.sh - memcheck over `syncplan solve` on every example and every fuzz regression input
# (each regression also as CSV and SVG of its own endpoint): no error, no leak (definite or
# indirect), and the same answer and exit status as without it.
set -u
bin=${1:?usage: valgrind.sh path/to/syncplan}
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
command -v valgrind >/dev/null || { echo "valgrind: FAIL: valgrind is not installed (tests/deps.sh installs it)" >&2; exit 1; }
suite_begin
out=$TEST_TMP
trap suite_cleanup EXIT
run() { # endpoint file [format]
    local form=(--format "${3:-json}")
    # the answer without valgrind first: solve exits 0 for a 200 and 1 for any other answer
    "$bin" solve "${form[@]}" "$1" "$2" >"$out/plain" 2>/dev/null
    local want=$? got
    valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect \
        --show-leak-kinds=definite,indirect --error-exitcode=99 \
        "$bin" solve "${form[@]}" "$1" "$2" >"$out/vg" 2>"$out/log"
    got=$?
    # 99 is valgrind's own error status; anything but the plain run's status (0 or 1) is a
    # failure too (a crash, valgrind missing its tool, a usage error)
    if [ "$got" -eq "$want" ] && { [ "$want" -eq 0 ] || [ "$want" -eq 1 ]; } && cmp -s "$out/plain" "$out/vg"; then
        pass
    else
        fail "valgrind on solve ${form[*]} $1 $(basename "$2"): exit $got (without valgrind $want)"
        head -30 "$out/log" >&2
    fi
}
for f in "$top"/api/examples/*.json; do
    ep=$(endpoint_of "$f")
    if [ "$ep" = optimize ]; then # one start and (a front) three levels: the same code, ~1/8 the work
        jq '.optimize.starts = 1 | if (.optimize.objective.minimize | type) == "array"
            then .optimize.objective.points = 3 else . end' "$f" >"$out/$(basename "$f")"
        f=$out/$(basename "$f")
    fi
    run "$ep" "$f"
done
for f in "$top"/tests/fuzz/regressions/*; do
    for ep in plan pareto sweep batch inverse tolerance gearbox shift optimize; do
        run "$ep" "$f"
    done
    run "$(endpoint_of "$f")" "$f" csv
    run "$(endpoint_of "$f")" "$f" svg
done
suite_end valgrind
