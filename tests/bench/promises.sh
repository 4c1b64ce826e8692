#!/usr/bin/env bash
# promises.sh - `make bench-promises`: what the promises cost, side by side in one run. Three
# builds of bench_core: a baseline revision's release build (default main), this tree's release
# build (the asserts compiled out) and this tree's build/chk (the asserts on, as the unit tests
# run them). They run in alternating rounds; each figure is the best of its rounds, and the
# ratios are this release / baseline (should be 1 within noise) and checked / release. Then the
# same three builds of syncplan under callgrind over every example: instructions executed, which
# do not depend on the machine's load (BENCH_INSTRUCTIONS=0 skips it).
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
base=${BENCH_BASE:-main}
rounds=${BENCH_ROUNDS:-9}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git -C "$top" archive "$base" | tar -x -C "$work"
make -s -C "$work" NO_DEPS=1 build/bench_core build/syncplan >/dev/null
make -s -C "$top" build/bench_core build/chk/bench_core build/syncplan build/chk/syncplan >/dev/null
echo "bench_core of $base ($(git -C "$top" rev-parse --short "$base")), this tree's release and" \
     "its checked build, $rounds alternating rounds, best of each, $(date -u +%Y-%m-%d), $(nproc) cores"
for r in $(seq "$rounds"); do
    "$work/build/bench_core" | sed 's/^/base\t/' >>"$work/out"
    "$top/build/bench_core" | sed 's/^/release\t/' >>"$work/out"
    "$top/build/chk/bench_core" | sed 's/^/checked\t/' >>"$work/out"
done
# the figures: every numeric column of every row (its name is the row's first two fields)
awk -F'\t' '
    $3 ~ /^[a-z_]+$/ && $4 !~ /^[0-9.]+$/ { for (i = 4; i <= NF; i++) col[$2 "\t" i] = $i; next }
    { key = $2 "\t" $3
      for (i = 4; i <= NF; i++) if ($i ~ /^[0-9.]+$/ && col[$2 "\t" i] !~ /bytes|identical/) {
          unit = col[$2 "\t" i]; if (unit == "") unit = "ns"
          f = key " (" unit ")"
          if (!(f in seen)) { seen[f] = 1; order[++n] = f }
          v = $i + 0
          if (!((f, $1) in best) || v < best[f, $1]) best[f, $1] = v } }
    END { printf "%-52s %12s %12s %12s %9s %9s\n", "figure", "base", "release", "checked",
                 "rel/base", "chk/rel"
          lb = 0; lc = 0; m = 0
          for (k = 1; k <= n; k++) { f = order[k]; b = best[f, "base"]; r = best[f, "release"]
              c = best[f, "checked"]
              if (b > 0 && r > 0 && c > 0) {
                  printf "%-52s %12.4g %12.4g %12.4g %9.3f %9.3f\n", f, b, r, c, r / b, c / r
                  lb += log(r / b); lc += log(c / r); m++ } }
          if (m) printf "geometric mean over %d figures: release/base %.3f, checked/release %.3f\n",
                        m, exp(lb / m), exp(lc / m) }' "$work/out"

[ "${BENCH_INSTRUCTIONS:-1}" = 0 ] && exit 0
command -v valgrind >/dev/null || { echo "instructions: valgrind is not installed"; exit 0; }
. "$top/tests/lib.sh"
count() { # binary: instructions of `solve` over every example, summed
    local total=0 n f
    for f in "$top"/api/examples/*.json; do
        n=$(valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" solve "$(endpoint_of "$f")" \
            "$f" 2>&1 >/dev/null | sed -n 's/.*Collected : *//p')
        total=$((total + ${n:-0}))
    done
    echo "$total"
}
b=$(count "$work/build/syncplan")
r=$(count "$top/build/syncplan")
c=$(count "$top/build/chk/syncplan")
echo
echo "instructions of syncplan solve over the $(ls "$top"/api/examples/*.json | wc -l) examples (callgrind):"
awk -v b="$b" -v r="$r" -v c="$c" 'BEGIN { printf "  base %d, release %d, checked %d: release/base %.4f, checked/release %.4f\n", b, r, c, r / b, c / r }'
