#!/usr/bin/env bash
# startup.sh - how `syncplan serve` starts: --log-format text, a port in use, a bad --bind.
BIN=${1:?usage: startup.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
[ -z "$EXTERNAL" ] || { echo "startup: nothing to start against an external server"; pass; finish startup; exit; }

# --log-format text: the start line reads as TS LEVEL msg key=value, one request line per request
start_server --log-format text || { echo "startup: cannot start"; exit 1; }
curl -s -o /dev/null "$BASE/healthz?x=1"
stop_server
text_log() {
    grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:.]+Z info  start version=[0-9.]+ bind=127\.0\.0\.1 port=[0-9]+ ' "$TMP/server.log" &&
        grep -Eq ' info  request .*path=/healthz.* status=200' "$TMP/server.log" &&
        grep -Eq ' info  stopped unfinished=0$' "$TMP/server.log" && grep -q 'log_format=text' "$TMP/server.log" &&
        ! grep -q '^{' "$TMP/server.log"
}
check "--log-format text: TS LEVEL msg key=value lines, start to stop" text_log
bad_format() { ! "$BIN" serve --log-format xml 2>"$TMP/e" && grep -q -- "--log-format: 'xml' is not json or text" "$TMP/e"; }
check "--log-format xml: refused, naming the flag" bad_format

# A port in use: one line on stderr naming --port, exit 1 (not libmicrohttpd's line and a second)
start_server || exit 1
clash() {
    local rc
    timeout 10 "$BIN" serve --port "$PORT" >"$TMP/o" 2>"$TMP/e"
    rc=$?
    [ $rc -eq 1 ] || { echo "exit $rc"; return 1; }
    [ "$(wc -l <"$TMP/e")" -eq 1 ] || { echo "more than one line:"; cat "$TMP/e"; return 1; }
    jq -e --argjson p "$PORT" '.level == "error" and (.msg | test("port \($p) .*in use.*--port")) and .port == $p' "$TMP/e" >/dev/null
}
check "a port in use: one error line naming --port, exit 1" clash
clash_text() {
    timeout 10 "$BIN" serve --port "$PORT" --log-format text 2>&1 >/dev/null | tee "$TMP/e" | grep -q "is in use by another program: choose another with --port PORT" &&
        [ "$(wc -l <"$TMP/e")" -eq 1 ] && [ "$(grep -o 'Address already in use' "$TMP/e" | wc -l)" -le 1 ]
}
check "a port in use, text log: the same single line" clash_text
clash_log_file() { # the log goes to a file: the terminal still hears the one line
    timeout 10 "$BIN" serve --port "$PORT" --log-file "$TMP/file.log" 2>"$TMP/e" >/dev/null
    grep -q '^syncplan serve: port .* --port PORT' "$TMP/e" && [ "$(wc -l <"$TMP/e")" -eq 1 ] && grep -q -- '--port' "$TMP/file.log"
}
check "a port in use with --log-file: the line in the file and on stderr" clash_log_file
stop_server
bad_bind() { ! timeout 10 "$BIN" serve --bind 192.0.2.1 --port 8080 2>"$TMP/e" >/dev/null && grep -q 'change --bind' "$TMP/e" && [ "$(wc -l <"$TMP/e")" -eq 1 ]; }
check "--bind to an address this machine lacks: one line naming --bind" bad_bind
finish startup
