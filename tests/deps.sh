#!/usr/bin/env bash
# deps.sh - installs the Debian packages syncplan builds and tests with, when any is missing.
set -euo pipefail
# Each suite's tool is here, so that no suite can pass for want of it: valgrind (memcheck),
# clang and libclang-rt-14-dev (libFuzzer and its sanitizer runtimes, make fuzz), openssl (the
# TLS certificate of tests/http/auth.sh), libxml2-utils (xmllint for every SVG), chromium (the
# playground's browser tests and the figures' renders; driven by npm playwright-core, which is
# installed under build/ and never downloads a browser), python3-requests and -matplotlib (the
# client example of the README, run by make test). libsundials-dev (CVODES's headers) and
# libsundials-cvodes6 (its library, which holds its serial vectors too) build and serve the
# coupled model; the runtime package is named so that serving never depends on -dev's pull.
# libnlopt-dev and libnlopt0 likewise: NLopt's SLSQP, MMA and COBYLA for /v1/optimize.
pkgs=(gcc make libmicrohttpd-dev libcjson-dev libsundials-dev libsundials-cvodes6 libcmocka-dev python3 python3-scipy python3-numpy
      libnlopt-dev libnlopt0
      jq curl clang-format prometheus wrk nginx-light gettext-base valgrind clang
      libclang-rt-14-dev openssl libxml2-utils chromium python3-requests python3-matplotlib
      fonts-dejavu-core)
missing=()
for p in "${pkgs[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js (for the OpenAPI lint) may come from elsewhere on the machine; Debian's otherwise.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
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
