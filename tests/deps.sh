#!/usr/bin/env bash
# deps.sh - installs the Debian packages syncplan builds, serves and tests with, when any is missing.
# usage: deps.sh build|test   (build: what `make run` needs; test: that and every suite's tools)
#        deps.sh --list build|test   (prints that list alone, one package a line)
set -euo pipefail
# Building and serving: a C compiler and make, the three libraries, python3 (which embeds the
# OpenAPI document and the playground into the binary). libsundials-dev (CVODES's headers) and
# libsundials-cvodes6 (its library, which holds its serial vectors too) build and serve the
# coupled model; the runtime package is named so that serving never depends on -dev's pull.
build_pkgs=(gcc make libc6-dev libmicrohttpd-dev libcjson-dev libsundials-dev libsundials-cvodes6 libnlopt-dev libnlopt0 python3)
# Testing: each suite's tool is here, so that no suite can pass for want of it: valgrind
# (memcheck), clang and libclang-rt-14-dev (libFuzzer and its sanitizer runtimes, make fuzz),
# openssl (the TLS certificate of tests/http/auth.sh), libxml2-utils (xmllint for every SVG),
# chromium (the playground's browser tests and the figures' renders; driven by npm
# playwright-core, which is installed under build/ and never downloads a browser),
# python3-requests and -matplotlib (the client example of the README, run by make test), man-db
# (the installed man page read by make install-check).
test_pkgs=(libcmocka-dev python3-scipy python3-numpy jq curl clang-format prometheus wrk nginx-light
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
    *) echo "usage: deps.sh build|test | deps.sh --list build|test" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js (for the OpenAPI lint) may come from elsewhere on the machine; Debian's otherwise.
if [ "$what" = test ] && { ! command -v node >/dev/null || ! command -v npm >/dev/null; }; then
    missing+=(nodejs npm)
fi
[ ${#missing[@]} -eq 0 ] && exit 0
echo "deps: installing ${missing[*]}" >&2
if [ "$(id -u)" -ne 0 ]; then
    echo "deps: not root: run 'sudo apt-get install -y ${missing[*]}'" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get -o DPkg::Lock::Timeout=900 update -q >/dev/null
apt-get -o DPkg::Lock::Timeout=900 install -y -q --no-install-recommends "${missing[@]}" >/dev/null
