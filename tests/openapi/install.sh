#!/usr/bin/env bash
# install.sh - installs the pinned npm tools of tests/openapi/package.json under build/node, once.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
modules="$(cd "$here/../.." && pwd)/build/node"
if [ ! -x "$modules/node_modules/.bin/redocly" ] || [ ! -d "$modules/node_modules/kubernetes-models" ] ||
   [ "$here/package.json" -nt "$modules/package.json" ]; then
    mkdir -p "$modules"
    cp "$here/package.json" "$modules/package.json"
    (cd "$modules" && npm install --no-audit --no-fund --loglevel=error >/dev/null)
fi
echo "$modules"
