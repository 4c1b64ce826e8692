#!/usr/bin/env bash
# same_as.sh - `make bytes BASE=ref`: every example of ref answered byte for byte as ref answers it.
# Builds ref's syncplan from `git archive` in a temporary folder, then runs both binaries on each
# of ref's api/examples/*.json (as JSON, CSV and SVG) and compares the bytes. A regression check
# of bytes only (the numeric checks are the unit tests and the SciPy suites): a branch that adds a
# model beside the paper's must leave every old request's answer as it was.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
base=${1:-main}
ours="$top/build/syncplan"
[ -x "$ours" ] || { echo "same_as: build/syncplan is missing (make build/syncplan)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
git -C "$top" archive "$base" | tar -x -C "$tmp"
make -s -C "$tmp" NO_DEPS=1 -j2 build/syncplan >"$tmp/build.log" 2>&1 ||
    { cat "$tmp/build.log" >&2; echo "same_as: $base does not build" >&2; exit 2; }
theirs="$tmp/build/syncplan"
n=0 bad=0
for f in "$tmp"/api/examples/*.json; do
    name=$(basename "$f" .json)
    case $name in
    sweep*) ep=sweep ;; pareto*) ep=pareto ;; batch*) ep=batch ;; inverse*) ep=inverse ;;
    tolerance*) ep=tolerance ;; optimize*) ep=optimize ;; *) ep=plan ;;
    esac
    for fmt in json csv svg; do
        n=$((n + 1))
        if ! cmp -s <("$theirs" solve --format "$fmt" "$ep" "$f" 2>&1) \
            <("$ours" solve --format "$fmt" "$ep" "$f" 2>&1); then
            echo "differs: $name ($ep, $fmt)"
            bad=$((bad + 1))
        fi
    done
done
echo "same_as $base: $n answers of $(ls "$tmp"/api/examples/*.json | wc -l) examples, $bad differ"
[ "$bad" -eq 0 ]
