#!/usr/bin/env bash
# lib.sh - what every bash suite shares; sourced, defines functions only.

# endpoint_of FILE: the endpoint an example or request file is for, from its name: pareto*,
# sweep* and batch* are for those endpoints, everything else for plan. One rule for all suites.
endpoint_of() {
    case $(basename "$1" .json) in
        pareto*) echo pareto ;;
        sweep*) echo sweep ;;
        batch*) echo batch ;;
        *) echo plan ;;
    esac
}
