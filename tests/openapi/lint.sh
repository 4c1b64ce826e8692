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
# the x-unit of every request member against the api's unit table, and in sweep CSVs and axes
NODE_PATH="$modules/node_modules" node -e 'const fs = require("fs");
fs.writeFileSync(process.argv[2], JSON.stringify(require("yaml").parse(fs.readFileSync(process.argv[1], "utf8"))));' \
    "$top/api/openapi.yaml" "$top/build/openapi.json"
/usr/bin/python3 "$here/units.py" "$bin" "$top/build/openapi.json"
