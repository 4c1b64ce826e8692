#!/usr/bin/env bash
# openapi.sh - the server's answers (every example, refusals, probes) against api/openapi.yaml.
BIN=${1:?usage: openapi.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
modules=$("$TOP/tests/openapi/install.sh")
start_server || exit 1
NODE_PATH="$modules/node_modules" node "$TOP/tests/openapi/validate.mjs" "$BIN" "$TOP" "$BASE"
rc=$?
[ -n "$EXTERNAL" ] || stop_server
exit $rc
