#!/usr/bin/env bash
# run.sh - the playground, the figures and /docs in a real browser: Debian's chromium, headless, driven
# by npm playwright-core (pinned in package.json, installed under build/browser; it downloads no
# browser). Screenshots go to build/browser/. Fails when chromium or the module is missing.
set -u
BIN=${1:?usage: run.sh path/to/syncplan}
here=$(cd "$(dirname "$0")" && pwd)
top=$(cd "$here/../.." && pwd)
. "$top/tests/http/lib.sh"
command -v chromium >/dev/null || { echo "browser: FAIL: chromium is not installed (tests/deps.sh installs it)" >&2; exit 1; }
modules="$top/build/browser"
if [ ! -d "$modules/node_modules/playwright-core" ] || [ "$here/package.json" -nt "$modules/package.json" ]; then
    mkdir -p "$modules"
    cp "$here/package.json" "$modules/package.json"
    (cd "$modules" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm install --no-audit --no-fund --loglevel=error >/dev/null) ||
        { echo "browser: FAIL: npm install playwright-core" >&2; exit 1; }
fi
token=$(head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n')
printf '%s\n' "$token" >"$TMP/token"
chmod 600 "$TMP/token" # the server refuses a token file others may read
start_server || exit 1
# a second server that asks for a token
"$BIN" serve --port 0 --token-file "$TMP/token" >"$TMP/auth.out" 2>"$TMP/auth.log" &
AUTH_PID=$!
AUTH_PORT=$(listening_port "$TMP/auth.out" "$AUTH_PID") && wait_ready "http://127.0.0.1:$AUTH_PORT" ||
    { echo "browser: FAIL: the token server did not start" >&2; exit 1; }
mkdir -p "$top/build/browser/shots"
curl -s "$BASE/examples.json" >"$top/build/browser/examples.json"
NODE_PATH="$modules/node_modules" node "$here/playground.mjs" "$BASE" "http://127.0.0.1:$AUTH_PORT" "$token" \
    "$top/build/browser/shots" "$BIN" "$top"
rc=$?
NODE_PATH="$modules/node_modules" node "$here/docs.mjs" "$BASE" "$top/build/browser/shots" "$top" || rc=1
kill "$AUTH_PID" 2>/dev/null
wait "$AUTH_PID" 2>/dev/null
stop_server
exit $rc
