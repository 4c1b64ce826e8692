#!/usr/bin/env bash
# run.sh - `make bench`: the core and encoder figures and the SciPy peer, side by side in one run.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
echo "syncplan benchmark on $(nproc) cores, $(date -u +%Y-%m-%d)"
"$top/build/bench_core" | tee "$out"
/usr/bin/python3 "$top/tests/bench/scipy_peer.py" | tee -a "$out"
echo
echo "ratios (SciPy peer time / syncplan full plan solve, same scenario, same run):"
awk -F'\t' '$1 == "solve" { c[$2] = $3 } $1 == "scipy" { s[$2] = $3 }
    END { for (k in s) if (k in c) printf "  %-18s %12.0f x faster\n", k, s[k] * 1000 / c[k] }' "$out"
