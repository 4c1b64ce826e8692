#!/usr/bin/env bash
# lib.sh - what every bash suite shares; sourced, defines functions only.

# endpoint_of FILE: the endpoint an example or request file is for, from its name: pareto*,
# sweep*, batch*, inverse* and tolerance* are for those endpoints, everything else for plan.
# One rule for all suites (tests/openapi/validate.mjs reads ENDPOINT_PREFIXES below).
ENDPOINT_PREFIXES="pareto sweep batch inverse tolerance"
endpoint_of() {
    local name p
    name=$(basename "$1" .json)
    for p in $ENDPOINT_PREFIXES; do
        case $name in "$p"*) echo "$p"; return ;; esac
    done
    echo plan
}
