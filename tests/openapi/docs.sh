#!/usr/bin/env bash
# docs.sh - writes api/docs.html (GET /docs) from api/openapi.yaml with Redoc; --check: is it current
# usage: docs.sh [--check]   The page is committed so that building needs no npm (make run);
# writing it needs the pinned @redocly/cli of package.json (make docs), as does checking it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
modules=$("$here/install.sh")
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true
out="$top/build/docs.html"
# --inlineBundle: Redoc's scripts inside the page, not from Redocly's CDN (the server's CSP
# allows nothing from elsewhere); hideDownloadButtons: the YAML is one link away (/openapi.yaml).
"$modules/node_modules/.bin/redocly" build-docs "$top/api/openapi.yaml" --inlineBundle \
    --title "syncplan API reference" --openapi.hideDownloadButtons=true -o "$out" >"$top/build/docs.log" 2>&1 ||
    { cat "$top/build/docs.log"; echo "docs: redocly build-docs failed"; exit 1; }
if [ "${1:-}" = --check ]; then
    cmp -s "$out" "$top/api/docs.html" ||
        { echo "docs: api/docs.html is stale against api/openapi.yaml: make docs"; exit 1; }
    echo "docs: api/docs.html is current ($(wc -c <"$out") bytes, Redoc of api/openapi.yaml)"
else
    mv "$out" "$top/api/docs.html"
fi
