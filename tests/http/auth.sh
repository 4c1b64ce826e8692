#!/usr/bin/env bash
# auth.sh - the optional bearer token: /v1/* answers 401 with WWW-Authenticate unless the token
# matches; the probes and /metrics stay open. And TLS with a certificate made here.
BIN=${1:?usage: auth.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
# against an external server (a container) there is nothing to start with a token or TLS: the
# HTTP suites of make test run this file against the built binary
[ -n "$EXTERNAL" ] && { echo "auth: not for an external server (it starts its own)"; exit 0; }

token=$(head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n')
printf '%s\n' "$token" >"$TMP/token"
chmod 644 "$TMP/token"
readable_refused() { # as ssh refuses a key others may read
    ! "$BIN" serve --port 0 --token-file "$TMP/token" >/dev/null 2>"$TMP/e" && grep -q "group or others" "$TMP/e"
}
check "a token file readable by others is refused at start" readable_refused
chmod 600 "$TMP/token"
start_server --token-file "$TMP/token" || exit 1
code() { curl -s -o "$TMP/b" -D "$TMP/h" -w '%{http_code}' "$@"; }
J=(-H 'Content-Type: application/json' --data-binary @"$EXAMPLES/plan.json")
missing() {
    [ "$(code "${J[@]}" "$BASE/v1/plan")" = 401 ] &&
        grep -qi '^www-authenticate: Bearer realm="syncplan"' "$TMP/h" &&
        jq -e '.type == "/problems/unauthorized" and .status == 401' "$TMP/b" >/dev/null
}
check "no token: 401 with WWW-Authenticate: Bearer" missing
wrong() {
    [ "$(code "${J[@]}" -H "Authorization: Bearer ${token}x" "$BASE/v1/plan")" = 401 ] &&
        grep -qi 'error="invalid_token"' "$TMP/h" &&
        [ "$(code "${J[@]}" -H "Authorization: Bearer ${token:0:20}" "$BASE/v1/plan")" = 401 ] &&
        [ "$(code "${J[@]}" -H "Authorization: Basic $token" "$BASE/v1/plan")" = 401 ] &&
        [ "$(code "${J[@]}" -H "Authorization: Bearer" "$BASE/v1/plan")" = 401 ]
}
check "a wrong, short, other-scheme or empty token: 401" wrong
right() {
    [ "$(code "${J[@]}" -H "Authorization: Bearer $token" "$BASE/v1/plan")" = 200 ] &&
        "$BIN" solve plan "$EXAMPLES/plan.json" | cmp - "$TMP/b" &&
        [ "$(code "${J[@]}" -H "authorization: bearer $token" "$BASE/v1/plan")" = 200 ]
}
check "the right token: 200 (scheme in any case)" right
open_probes() {
    for p in /healthz /readyz /metrics /openapi.yaml; do
        [ "$(code "$BASE$p")" = 200 ] || return 1
    done
}
check "probes, /metrics and /openapi.yaml stay open" open_probes
open_pages() { # and the pages a browser needs to reach the playground at all
    [ "$(code "$BASE/")" = 200 ] && [ "$(code "$BASE/examples.json")" = 200 ] && [ "$(code "$BASE/docs")" = 200 ] &&
        [ "$(code "$BASE/problems/unauthorized")" = 200 ]
}
check "the playground, /examples.json, /docs and the problem pages stay open (the README's list)" open_pages
unknown_is_401() { # no route can be listed without the token: known or not, 401
    for p in /v2/plan /nope /v1/plans /problems/nonsense /.env; do
        [ "$(code "$BASE$p")" = 401 ] || { echo "$p: $(cat "$TMP/b")"; return 1; }
    done
    [ "$(code -H "Authorization: Bearer $token" "$BASE/nope")" = 404 ]
}
check "every path that is not open is 401 without the token, unknown ones too" unknown_is_401
no_continue_before_401() { # the client that waits for 100 Continue is told 401 instead
    curl -sv -o "$TMP/b" -w '%{http_code}' -H 'Expect: 100-continue' "${J[@]}" "$BASE/v1/plan" >"$TMP/code" 2>"$TMP/v"
    [ "$(cat "$TMP/code")" = 401 ] && ! grep -q "100 Continue" "$TMP/v"
}
check "401 comes before any 100 Continue" no_continue_before_401
reread_on_hup() { # SIGHUP rereads the token file: the new token works, the old one no longer
    local new
    new=$(head -c 24 /dev/urandom | od -An -tx1 | tr -d ' \n')
    printf '%s\n' "$new" >"$TMP/token.new" && chmod 600 "$TMP/token.new" && mv "$TMP/token.new" "$TMP/token"
    kill -HUP "$SERVER_PID"
    local i
    for i in $(seq 1 50); do
        grep -q '"token_file":"reread"' "$TMP/server.log" && break
        sleep 0.1
    done
    [ "$(code "${J[@]}" -H "Authorization: Bearer $new" "$BASE/v1/plan")" = 200 ] &&
        [ "$(code "${J[@]}" -H "Authorization: Bearer $token" "$BASE/v1/plan")" = 401 ] &&
        kill -0 "$SERVER_PID"
}
check "SIGHUP rereads the token file, and the server goes on" reread_on_hup
keepalive_after_401() {
    curl -sv -o /dev/null "${J[@]}" "$BASE/v1/plan" --next -o /dev/null "$BASE/healthz" 2>"$TMP/v"
    grep -q 'Re-using existing connection' "$TMP/v"
}
check "a 401 keeps the connection" keepalive_after_401
stop_server
short_token() {
    printf 'short\n' >"$TMP/short" && chmod 600 "$TMP/short"
    ! "$BIN" serve --port 0 --token-file "$TMP/short" >/dev/null 2>"$TMP/e" && grep -q "at least 16" "$TMP/e"
}
check "a token under 16 characters is refused at start" short_token

# TLS: a self-signed certificate for 127.0.0.1 made here (openssl is installed by tests/deps.sh;
# without it this suite fails rather than skips)
command -v openssl >/dev/null || { echo "auth: FAIL: openssl is not installed" >&2; exit 1; }
openssl req -x509 -newkey rsa:2048 -nodes -days 2 -subj "/CN=127.0.0.1" \
    -addext "subjectAltName=IP:127.0.0.1" -keyout "$TMP/key.pem" -out "$TMP/cert.pem" >/dev/null 2>&1
"$BIN" serve --port 0 --tls-cert "$TMP/cert.pem" --tls-key "$TMP/key.pem" >"$TMP/server.out" 2>"$TMP/server.log" &
SERVER_PID=$!
PORT=$(listening_port "$TMP/server.out" "$SERVER_PID") || PORT=
# every TLS check first requires the TLS server to be up and to answer with its certificate, so
# that none of the refusals below can pass because nothing was listening
tls_up() {
    [ -n "$PORT" ] &&
        [ "$(curl -s --cacert "$TMP/cert.pem" -o /dev/null -w '%{http_code}' "https://127.0.0.1:$PORT/healthz")" = 200 ]
}
check "TLS: the server announced https and answers with its certificate" tls_up
tls_ok() {
    tls_up &&
        [ "$(curl -s --cacert "$TMP/cert.pem" -o "$TMP/b" -w '%{http_code}' "${J[@]}" "https://127.0.0.1:$PORT/v1/plan")" = 200 ] &&
        "$BIN" solve plan "$EXAMPLES/plan.json" | cmp - "$TMP/b"
}
check "TLS: curl --cacert gets the plan" tls_ok
unknown_cert() { # curl 60: the peer's certificate cannot be authenticated
    tls_up || return 1
    curl -s -o /dev/null "https://127.0.0.1:$PORT/healthz"
    [ $? -eq 60 ]
}
check "TLS: an unknown certificate is refused by the client (curl exit 60)" unknown_cert
plain_on_tls() { # the server speaks TLS only: no HTTP status comes back (curl 52 or 56)
    tls_up || return 1
    local out rc
    out=$(curl -s -m 3 -o /dev/null -w '%{http_code}' "http://127.0.0.1:$PORT/healthz")
    rc=$?
    [ "$out" = 000 ] && { [ $rc -eq 52 ] || [ $rc -eq 56 ]; } && tls_up
}
check "TLS: plain HTTP on the TLS port gets no answer, and the server goes on" plain_on_tls
stop_server
check "TLS server stops cleanly" test "$SERVER_RC" -eq 0
finish auth
