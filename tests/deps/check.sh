#!/usr/bin/env bash
# check.sh - `make run` installs no test tool: by deps.sh's own lists, and a fresh install simulated
set -u
here=$(cd "$(dirname "$0")" && pwd)
deps="$here/../deps.sh"
. "$here/../lib.sh"
suite_begin
trap suite_cleanup EXIT
tmp=$TEST_TMP
"$deps" --list build >"$tmp/build" && "$deps" --list test >"$tmp/test" || { echo "deps: cannot list"; exit 1; }
echo "make run installs (tests/deps.sh build): $(tr '\n' ' ' <"$tmp/build")"
echo "make test adds (tests/deps.sh test): $(tr '\n' ' ' <"$tmp/test")"
# The tools of the suites, by name, whichever list they were moved to; and the test list itself.
tools='^(chromium.*|valgrind.*|clang.*|libclang.*|nginx.*|wrk|podman.*|libcmocka.*|python3-(scipy|numpy|matplotlib|requests)|nodejs|npm|jq|curl|prometheus|openssl|libxml2-utils|gettext-base|man-db|runc|debootstrap)$'
no_test_tool() {
    local found
    found=$({ grep -E "$tools" "$1"; grep -Fxf "$tmp/test" "$1"; } | sort -u)
    [ -z "$found" ] || { echo "test tools in the run list: $found"; return 1; }
}
check "the run list names no test tool" no_test_tool "$tmp/build"
# make run calls deps.sh build, never the test list (its dry run names every command it runs)
run_asks_build_only() {
    make -n -C "$here/../.." run >"$tmp/dry" 2>&1 || { cat "$tmp/dry"; return 1; }
    grep -q 'tests/deps.sh build' "$tmp/dry" && ! grep -Eq 'tests/deps.sh( test|$| *;)' "$tmp/dry"
}
check "make run installs the run list only (tests/deps.sh build)" run_asks_build_only
check "every named test tool is in the test list" bash -c "! grep -Ev '$tools' '$tmp/test' | grep -Ev '^fonts-' | grep ."

# What apt would install for the run list on a machine with nothing installed (an empty dpkg
# status): the whole closure Debian's dependencies pull in, without recommends as deps.sh asks.
simulate() { # packages... -> the names apt would install, one a line
    : >"$tmp/status"
    apt-get -s -q -o Dir::State::status="$tmp/status" install --no-install-recommends "$@" 2>"$tmp/apt.err" |
        sed -n 's/^Inst \([^ ]*\) .*/\1/p' | sort -u
}
mapfile -t run <"$tmp/build"
simulate "${run[@]}" >"$tmp/closure"
if [ ! -s "$tmp/closure" ]; then
    fail "apt simulates the run list's install (apt-get update first?): $(head -3 "$tmp/apt.err")"
    suite_end deps
    exit
fi
grep -E "$tools" "$tmp/closure" | sort -u >"$tmp/found"
echo "a fresh Debian 12's make run: $(wc -l <"$tmp/closure") packages; test tools among them: $(tr '\n' ' ' <"$tmp/found")"
# Debian's libsundials-dev (the only package with CVODES's headers) depends on petsc-dev, whose
# libpetsc-real3.18-dev depends on valgrind-mpi: those come with the headers, not with the tests.
# Anything else found fails; so does valgrind arriving without libsundials-dev.
without_sundials() { simulate $(grep -vx libsundials-dev "$tmp/build") | grep -E "$tools"; }
only_through_sundials() {
    local extra
    extra=$(grep -vxE 'valgrind|valgrind-mpi' "$tmp/found")
    [ -z "$extra" ] || { echo "a fresh make run installs test tools: $extra"; return 1; }
    [ ! -s "$tmp/found" ] || {
        [ -z "$(without_sundials)" ] && echo "  (valgrind, valgrind-mpi: through libsundials-dev -> petsc-dev -> libpetsc-real3.18-dev)"
    }
}
check "a fresh install of the run list pulls in no test tool but libsundials-dev's" only_through_sundials
cat "$TEST_TMP/out" 2>/dev/null | grep -v '^$' || true
suite_end deps
