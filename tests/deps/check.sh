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
# The tools of the suites, by name, whichever list they were moved to (libsundials-dev: it brings
# valgrind); and the test list itself.
tools='^(libsundials-dev|chromium.*|valgrind.*|clang.*|libclang.*|nginx.*|wrk|podman.*|libcmocka.*|python3-(scipy|numpy|matplotlib|requests)|nodejs|npm|jq|curl|prometheus|openssl|libxml2-utils|gettext-base|man-db|runc|debootstrap)$'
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
# No exception: CVODES's headers come from libsundials-dev's .deb unpacked into build/, not from
# that package, whose petsc-dev pulls in MPI, gfortran and (libpetsc-real3.18-dev) valgrind.
no_tool_in_closure() {
    [ ! -s "$tmp/found" ] || { echo "a fresh make run installs test tools: $(tr '\n' ' ' <"$tmp/found")"; return 1; }
}
check "a fresh install of the run list pulls in no test tool" no_tool_in_closure
# The build takes those headers from build/sundials (gcc -M of the Makefile's own compile line
# for every core file that includes CVODES), links the runtime library by its soname (no -dev
# link), and the headers are those of the installed library's version.
top=$(cd "$here/../.." && pwd)
sundials=${SUNDIALS:-build/sundials} # the Makefile's, relative to the top
headers_from_build() {
    local f obj cmd deps bad=0
    for f in $(grep -l '#include <\(cvodes\|nvector\|sundials\|sunlinsol\|sunmatrix\)/' "$top"/core/*.c); do
        f=${f#"$top"/}; obj=build/${f%.c}.o
        cmd=$(make -s -C "$top" -n -B NO_DEPS=1 "$obj" | grep -F -- " -c $f -o $obj") || { echo "no compile line for $f"; return 1; }
        deps=$(cd "$top" && eval "${cmd% -o *}" -M -MT x 2>&1 | tr ' \\' '\n\n' | grep -E '/(cvodes|nvector|sundials|sunlinsol|sunmatrix|sunnonlinsol)/')
        grep -q "^$sundials/usr/include/" <<<"$deps" || { echo "$f: no header from $sundials"; bad=1; }
        ! grep -v "^$sundials/usr/include/" <<<"$deps" | grep . || { echo "$f: SUNDIALS headers from outside $sundials"; bad=1; }
    done
    return $bad
}
check "CVODES's headers from $sundials (libsundials-dev's .deb), none from the system" headers_from_build
check "the headers' version is the installed libsundials-cvodes6's" bash -c \
    "[ \"\$(cat '$top/$sundials/version')\" = \"\$(dpkg-query -W -f='\${Version}' libsundials-cvodes6)\" ]"
links_by_soname() { make -s -C "$top" -n -B NO_DEPS=1 build/syncplan | grep -- '-o build/syncplan ' | grep -q -- ' -l:libsundials_cvodes.so.6 '; }
check "build/syncplan links libsundials_cvodes.so.6 by its soname" links_by_soname
cat "$TEST_TMP/out" 2>/dev/null | grep -v '^$' || true
suite_end deps
