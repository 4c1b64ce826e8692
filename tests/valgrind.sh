#!/usr/bin/env bash
# valgrind.sh - memcheck over `syncplan solve` on every example and every fuzz regression input:
# no error, no leak (definite or indirect).
set -u
bin=${1:?usage: valgrind.sh path/to/syncplan}
top=$(cd "$(dirname "$0")/.." && pwd)
pass=0
fail=0
run() { # endpoint file
    if valgrind -q --leak-check=full --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect \
        --error-exitcode=99 "$bin" solve "$1" "$2" >/dev/null 2>"$top/build/valgrind.log"; [ $? -ne 99 ]; then
        pass=$((pass + 1))
    else
        fail=$((fail + 1))
        echo "FAIL: valgrind on solve $1 $(basename "$2")" >&2
        head -30 "$top/build/valgrind.log" >&2
    fi
}
for f in "$top"/api/examples/*.json; do
    case $(basename "$f") in pareto*) ep=pareto ;; sweep*) ep=sweep ;; batch*) ep=batch ;; *) ep=plan ;; esac
    run "$ep" "$f"
done
for f in "$top"/tests/fuzz/regressions/*; do
    for ep in plan pareto sweep batch; do
        run "$ep" "$f"
    done
done
echo "valgrind: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
