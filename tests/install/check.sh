#!/usr/bin/env bash
# check.sh - `make install PREFIX=…` into a temporary prefix: the binary runs, its man page reads.
set -u
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
. "$here/../lib.sh"
suite_begin
trap suite_cleanup EXIT
prefix="$TEST_TMP/prefix with space"
check "make install PREFIX=<temporary>" make -s -C "$top" install PREFIX="$prefix"
bin="$prefix/bin/syncplan"
page="$prefix/share/man/man1/syncplan.1"
check "the binary is in PREFIX/bin, executable" test -x "$bin"
check "the man page is in PREFIX/share/man/man1" test -s "$page"
check "the installed binary runs: --version" bash -c "'$bin' --version | grep -Eq '^syncplan [0-9]+\.[0-9]+\.[0-9]+$'"
same_answer() { cmp <("$bin" solve plan "$top/api/examples/plan.json") <("$top/build/syncplan" solve plan "$top/api/examples/plan.json"); }
check "the installed binary answers as the built one" same_answer
# man renders the page without a warning from groff, with every section and what --help says
render() { MANWIDTH=120 man --warnings -l "$page" 2>"$TEST_TMP/warn" >"$TEST_TMP/page" && [ ! -s "$TEST_TMP/warn" ] || { cat "$TEST_TMP/warn"; return 1; }; }
check "man -l renders it without a warning" render
sections() {
    local s
    for s in NAME SYNOPSIS DESCRIPTION SERVE SOLVE HEALTH "EXIT STATUS" "SEE ALSO" LICENSE; do
        grep -q "^$s\$" "$TEST_TMP/page" || { echo "no section $s"; return 1; }
    done
}
check "the page has NAME, SYNOPSIS, DESCRIPTION, SERVE, SOLVE, HEALTH, EXIT STATUS, SEE ALSO, LICENSE" sections
every_flag() {
    local flag
    for flag in $("$bin" serve --help | sed -n 's/^  \(--[a-z-]*\) .*/\1/p') --format --peak-memory; do
        grep -q -- "$flag" "$TEST_TMP/page" || { echo "the page lacks $flag"; return 1; }
    done
    for ep in plan pareto sweep batch inverse tolerance; do
        grep -qw "$ep" "$TEST_TMP/page" || { echo "the page lacks $ep"; return 1; }
    done
}
check "the page names every flag of serve and solve and every endpoint" every_flag
check "make uninstall removes both" bash -c "make -s -C '$top' uninstall PREFIX='$prefix' && test ! -e '$bin' && test ! -e '$page'"
suite_end install
