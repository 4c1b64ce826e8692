#!/usr/bin/env bash
# deps.sh - installs the Debian packages syncplan builds, serves and tests with, when any is missing.
# usage: deps.sh build|test [DIR]   (build: what `make run` needs; test: that and every suite's
#        tools; DIR: where CVODES's headers are unpacked, the Makefile's build/sundials)
#        deps.sh --list build|test   (prints that list alone, one package a line)
set -euo pipefail
# Building and serving: a C compiler and make, the three libraries, python3 (which embeds the
# OpenAPI document and the playground into the binary). CVODES: its library libsundials-cvodes6
# (which holds its serial vectors and dense solver too) is installed; its headers are not, because
# Debian's only package of them, libsundials-dev, depends on petsc-dev, MPI, hypre, gfortran,
# cmake and valgrind. They are unpacked from that package's own .deb, of the installed library's
# version, into DIR (below): the build's, never committed, so nothing is vendored.
build_pkgs=(gcc make libc6-dev libmicrohttpd-dev libcjson-dev libsundials-cvodes6 libnlopt-dev libnlopt0 python3)
# Testing: libsundials-dev, whose system headers build other trees with NO_DEPS=1 (make bytes,
# make bench-promises build main's); each suite's tool is here, so that no suite can pass for want of it: valgrind
# (memcheck), clang and libclang-rt-14-dev (libFuzzer and its sanitizer runtimes, make fuzz),
# openssl (the TLS certificate of tests/http/auth.sh), libxml2-utils (xmllint for every SVG),
# chromium (the playground's browser tests and the figures' renders; driven by npm
# playwright-core, which is installed under build/ and never downloads a browser),
# python3-requests and -matplotlib (the client example of the README, run by make test), man-db
# (the installed man page read by make install-check).
test_pkgs=(libsundials-dev libcmocka-dev python3-scipy python3-numpy jq curl clang-format prometheus wrk nginx-light
           gettext-base valgrind clang libclang-rt-14-dev openssl libxml2-utils chromium
           python3-requests python3-matplotlib fonts-dejavu-core man-db)
what=${1:-test}
if [ "$what" = --list ]; then
    case ${2:-} in
        build) printf '%s\n' "${build_pkgs[@]}" ;;
        test) printf '%s\n' "${test_pkgs[@]}" ;;
        *) echo "usage: deps.sh --list build|test" >&2; exit 2 ;;
    esac
    exit 0
fi
case $what in
    build) pkgs=("${build_pkgs[@]}") ;;
    test) pkgs=("${build_pkgs[@]}" "${test_pkgs[@]}") ;;
    *) echo "usage: deps.sh build|test [DIR] | deps.sh --list build|test" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js (for the OpenAPI lint) may come from elsewhere on the machine; Debian's otherwise.
if [ "$what" = test ] && { ! command -v node >/dev/null || ! command -v npm >/dev/null; }; then
    missing+=(nodejs npm)
fi
# CVODES's headers from Debian's libsundials-dev .deb of the installed library's version, into
# DIR (usr/include only); DIR/version says which, so a new library brings its own headers.
cvodes_headers() ( # DIR
    set -euo pipefail
    dir=$1
    version=$(dpkg-query -W -f='${Version}' libsundials-cvodes6)
    [ "$(cat "$dir/version" 2>/dev/null)" = "$version" ] && [ -f "$dir/usr/include/cvodes/cvodes.h" ] && exit 0
    tmp=$(mktemp -d) && trap 'rm -rf "$tmp"' EXIT
    if ! (cd "$tmp" && apt-get download -q -o APT::Sandbox::User="$(id -un)" "libsundials-dev=$version" >/dev/null 2>"$tmp/err"); then
        [ "$(id -u)" -eq 0 ] || { cat "$tmp/err" >&2; echo "deps: cannot download libsundials-dev=$version (CVODES's headers): 'sudo apt-get update' first" >&2; exit 1; }
        apt-get -o DPkg::Lock::Timeout=900 update -q >/dev/null
        (cd "$tmp" && apt-get download -q -o APT::Sandbox::User=root "libsundials-dev=$version" >/dev/null) ||
            { echo "deps: Debian no longer has libsundials-dev=$version: 'apt-get install --only-upgrade libsundials-cvodes6'" >&2; exit 1; }
    fi
    mkdir -p "$tmp/x" "$(dirname "$dir")"
    dpkg-deb --fsys-tarfile "$tmp"/libsundials-dev_*.deb | tar -x -C "$tmp/x" ./usr/include
    echo "$version" >"$tmp/x/version"
    rm -rf "$dir" && mv "$tmp/x" "$dir"
    echo "deps: CVODES's headers of libsundials-dev $version unpacked into $dir" >&2
)
headers=${2:-}
if [ ${#missing[@]} -gt 0 ]; then
    echo "deps: installing ${missing[*]}" >&2
    if [ "$(id -u)" -ne 0 ]; then
        echo "deps: not root: run 'sudo apt-get install -y ${missing[*]}'" >&2
        exit 1
    fi
    export DEBIAN_FRONTEND=noninteractive
    apt-get -o DPkg::Lock::Timeout=900 update -q >/dev/null
    apt-get -o DPkg::Lock::Timeout=900 install -y -q --no-install-recommends "${missing[@]}" >/dev/null
fi
[ -z "$headers" ] || cvodes_headers "$headers"
