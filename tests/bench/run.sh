#!/usr/bin/env bash
# run.sh - `make bench`: the core and encoder figures and the SciPy peer, side by side in one run.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
out=$(mktemp)
echo "syncplan benchmark on $(nproc) cores, $(date -u +%Y-%m-%d)"
large=$(mktemp -d)
trap 'rm -f "$out"; rm -rf "$large"' EXIT
/usr/bin/python3 "$top/tests/bench/large_requests.py" "$large"
"$top/build/bench_core" "$large" | tee "$out"
/usr/bin/python3 "$top/tests/bench/scipy_peer.py" | tee -a "$out"
echo
echo "ratios, SciPy peer time / syncplan time, same scenario, same run (targets: t_s >= 10000 x,"
echo "whole plan >= 1000 x):"
printf '  %-18s %14s %14s\n' scenario "t_s alone" "whole plan"
awk -F'\t' '$1 == "solve" { plan[$2] = $3; ts[$2] = $4 } $1 == "scipy" && $3 ~ /^[0-9]/ { sp[$2] = $3; st[$2] = $4 }
    END { n = split("constant|3-harmonic|1000-point table", order, "|")
          for (i = 1; i <= n; i++) { k = order[i]
              if (k in sp && k in plan)
                  printf "  %-18s %12.0f x %12.0f x\n", k, st[k] * 1000 / ts[k], sp[k] * 1000 / plan[k] } }' "$out"
awk -F'\t' '$1 == "coupled" && $2 ~ /the solve$/ { ours = $3 } $1 == "scipy" && $2 == "coupled" { sp = $3 }
    END { if (ours > 0 && sp > 0)
              printf "  %-18s %12.0f x   (coupled, 20-point mu(v, T) table + temperature; target"\
                     " >= 100 x, <= 200 us: %.0f us)\n", "coupled", sp / ours, ours }' "$out"
awk -F'\t' '$1 == "threads" && $2 == "large-gearbox.json" {
    printf "\ngearbox, 6 speeds, all 30 shifts at 3 oil temperatures (90 plans): %s ms on 1 thread, %s ms on 2 (target <= 20 ms), speed-up %s x\n", $3, $4, $5 }' "$out"
echo "a whole shift (single-cone example, no trajectory; target <= 500 us), SciPy peer"
echo "(tests/scipy/shift_model.py) / syncplan, same run:"
awk -F'\t' '$1 == "shift" && $2 == "single cone" { us = $3 } $1 == "scipy" && $2 == "shift" { sp = $3 }
    END { if (us > 0 && sp > 0) printf "  syncplan %.1f us, SciPy %.0f us: %.0f x\n", us, sp, sp / us }' "$out"
