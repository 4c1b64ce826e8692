#!/usr/bin/env bash
# run.sh - `make fuzz`: runs each endpoint's libFuzzer harness for FUZZ_SECONDS, seeded from
# api/examples, the regressions and tests/fuzz/seeds/ENDPOINT; a crash or leak fails, and its
# input is left in build/fuzz.
set -u
top=$(cd "$(dirname "$0")/../.." && pwd)
secs=${FUZZ_SECONDS:-60}
rc=0
total=0
for ep in plan pareto sweep batch inverse tolerance gearbox shift optimize; do
    corpus="$top/build/fuzz/corpus-$ep"
    mkdir -p "$corpus" "$top/build/fuzz/artifacts"
    cp "$top"/api/examples/*.json "$corpus"/ 2>/dev/null
    cp "$top"/tests/fuzz/regressions/* "$corpus"/ 2>/dev/null
    cp "$top"/tests/fuzz/seeds/"$ep"/* "$corpus"/ 2>/dev/null # the endpoint's own small seeds
    log="$top/build/fuzz/$ep.log"
    # -timeout flags an input as hung: 60 s, as the sanitized -O1 build runs bounded work about
    # 15 times slower than the release build (a coupled plan with its gradient, 2 solves per
    # parameter, takes 1 s in build/syncplan and was flagged at 10 s; its solves are bounded by
    # SYNC_COUPLED_MAX_STEPS, not yet by the request's deadline)
    "$top/build/fuzz/fuzz_$ep" -max_total_time="$secs" -dict="$top/tests/fuzz/syncplan.dict" \
        -max_len=16384 -timeout=60 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$top/build/fuzz/artifacts/$ep-" "$corpus" >"$log" 2>&1
    status=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    total=$((total + ${runs:-0}))
    if [ $status -ne 0 ]; then
        rc=1
        echo "fuzz $ep: FAILED after ${runs:-?} executions; see $log and build/fuzz/artifacts/"
        grep -E "ERROR|SUMMARY|runtime error" "$log" | head -5
    else
        echo "fuzz $ep: ${runs:-0} executions in ${secs} s, clean ($(ls "$corpus" | wc -l) corpus inputs)"
    fi
done
echo "fuzz: $total executions in all"
exit $rc
