#!/usr/bin/env bash
# run-unit.sh - runs each cmocka test binary given; fails when any fails.
set -u
rc=0
for t in "$@"; do
    "$t" || rc=1
done
exit $rc
