#!/usr/bin/env bash
# run-all.sh - `make test`: builds, then runs every suite; prints one summary line and fails if any failed.
set -u
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
passed=0
failed=0
failures=()
suite() { # name, command...
    local name=$1 start end
    shift
    start=$(date +%s)
    echo "=== $name"
    if "$@"; then
        passed=$((passed + 1))
        end=$(date +%s)
        echo "=== $name: ok ($((end - start)) s)"
    else
        failed=$((failed + 1))
        failures+=("$name")
        echo "=== $name: FAILED"
    fi
}
suite "build (warnings are errors)" make -s -j"$jobs" all
suite "make run installs no test tool (a fresh install simulated)" make -s deps-check
suite "format (.clang-format)" make -s format-check
suite "the floors: no include points up, no circle of files" make -s layers
suite "the limits: one header, and the documents say its values" make -s limits
suite "number printing: Ryu's tables current, digits = Python's repr" make -s numbers
suite "the README's figures are current (make figures)" make -s figures-check
suite "GET /docs's page is current against api/openapi.yaml (make docs)" make -s docs-page-check
suite "unit tests" make -s -j"$jobs" unit
suite "unit tests under ASan+UBSan" make -s -j"$jobs" unit-san
suite "the thread pool under ThreadSanitizer" make -s unit-tsan
suite "CLI suite" make -s cli
suite "the READMEs' examples: run, and their outputs as printed" make -s docs-check
suite "make install into a temporary PREFIX: the binary and its man page" make -s install-check
suite "CLI suite under ASan+UBSan" make -s -j"$jobs" cli-san
suite "HTTP suites (curl)" make -s http
suite "HTTP suites against the ASan+UBSan server" make -s -j"$jobs" http-san
suite "load: 30 s of wrk, 256 connections, valid and invalid mixed" make -s load
suite "scale-out: three replicas behind nginx, one killed under load" make -s scale
suite "Kubernetes manifests against the Kubernetes schemas" make -s k8s
suite "fuzz regressions replayed under ASan+UBSan" make -s -j"$jobs" fuzz-replay
suite "valgrind memcheck over every example and regression" make -s valgrind
suite "the playground and every figure in headless Chromium" make -s browser
suite "the README's Python client (requests, matplotlib)" make -s clients
suite "SciPy cross-check" make -s scipy
suite "OpenAPI lint and answer validation" make -s openapi
echo
if [ "$failed" -gt 0 ]; then
    printf 'failed suites: %s\n' "${failures[*]}"
fi
echo "suites: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
