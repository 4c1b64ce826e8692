#!/usr/bin/env bash
# lint.sh - lints api/openapi.yaml with Redocly CLI and validates every example's answer against it.
set -euo pipefail
bin=${1:?usage: lint.sh path/to/syncplan}
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
# npm packages live under build/ (never committed); installed once, pinned in package.json.
modules=$("$here/install.sh")
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
"$modules/node_modules/.bin/redocly" lint --config "$here/redocly.yaml" "$top/api/openapi.yaml" \
    >"$top/build/redocly.log" 2>&1 || { cat "$top/build/redocly.log"; echo "openapi: lint failed"; exit 1; }
tail -n 3 "$top/build/redocly.log"
NODE_PATH="$modules/node_modules" node "$here/validate.mjs" "$bin" "$top"
