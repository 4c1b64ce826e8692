#!/usr/bin/env bash
# formats.sh - content negotiation: Accept and ?format= give CSV and SVG of every example,
# byte-identical to `syncplan solve --format`, and ?format=bundle all three at once; anything
# else is a 406; problems stay JSON.
BIN=${1:?usage: formats.sh path/to/syncplan}
. "$(dirname "$0")/lib.sh"
start_server || exit 1
code() { curl -s -o "$TMP/b" -w '%{http_code} %{content_type}' -H 'Content-Type: application/json' "$@"; }
every_example_in_every_form() {
    local f ep got want
    for f in "$EXAMPLES"/*.json; do
        ep=$(endpoint_of "$f")
        for form in "csv text/csv; charset=utf-8; header=present" "svg image/svg+xml"; do
            local fmt=${form%% *} type=${form#* }
            accept=$([ "$fmt" = csv ] && echo text/csv || echo image/svg+xml)
            got=$(code -H "Accept: $accept" --data-binary @"$f" "$BASE/v1/$ep")
            [ "$got" = "200 $type" ] || { echo "$(basename "$f") $fmt: $got"; return 1; }
            "$BIN" solve --format "$fmt" "$ep" "$f" | cmp -s - "$TMP/b" ||
                { echo "$(basename "$f") $fmt: differs from syncplan solve --format"; return 1; }
            got=$(code --data-binary @"$f" "$BASE/v1/$ep?format=$fmt")
            [ "$got" = "200 $type" ] || { echo "?format=$fmt: $got"; return 1; }
        done
    done
}
check "every example as CSV and SVG, by Accept and by ?format=, equal to solve --format" every_example_in_every_form
# the playground's one request: its answer, figure and table from one computation, each the
# bytes the three forms give on their own
every_example_bundled() {
    local f ep
    for f in "$EXAMPLES"/*.json; do
        ep=$(endpoint_of "$f")
        [ "$(code --data-binary @"$f" "$BASE/v1/$ep?format=bundle")" = "200 application/json" ] ||
            { echo "$(basename "$f"): not a 200"; return 1; }
        cp "$TMP/b" "$TMP/bundle"
        jq -j .svg "$TMP/bundle" | cmp -s - <("$BIN" solve --format svg "$ep" "$f") ||
            { echo "$(basename "$f"): its svg differs"; return 1; }
        jq -j .csv "$TMP/bundle" | cmp -s - <("$BIN" solve --format csv "$ep" "$f") ||
            { echo "$(basename "$f"): its csv differs"; return 1; }
        jq -S .answer "$TMP/bundle" | cmp -s - <("$BIN" solve "$ep" "$f" | jq -S .) ||
            { echo "$(basename "$f"): its answer differs"; return 1; }
    done
    [ "$(code --data-binary '{"inertia":{}}' "$BASE/v1/plan?format=bundle")" = "422 application/problem+json" ]
}
check "?format=bundle: every example's JSON, SVG and CSV in one answer, each as on its own" every_example_bundled
json_by_default() {
    [ "$(code --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "200 application/json" ] &&
        [ "$(code -H 'Accept: */*' --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "200 application/json" ] &&
        [ "$(code -H 'Accept: text/html, application/*;q=0.5' --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "200 application/json" ] &&
        [ "$(code -H 'Accept: text/csv;q=0.4, image/svg+xml;q=0.9' --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "200 image/svg+xml" ]
}
check "no Accept, */*, application/* give JSON; q values are honoured" json_by_default
not_acceptable() {
    [ "$(code -H 'Accept: application/xml' --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "406 application/problem+json" ] &&
        jq -e '.type == "/problems/not-acceptable" and (.detail | test("text/csv")) and (.detail | test("image/svg"))' "$TMP/b" >/dev/null &&
        [ "$(code -H 'Accept: text/csv;q=0' --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan")" = "406 application/problem+json" ] &&
        [ "$(code --data-binary @"$EXAMPLES/plan.json" "$BASE/v1/plan?format=xlsx")" = "406 application/problem+json" ]
}
check "an Accept that allows none of the three is a 406 listing them" not_acceptable
problems_stay_json() {
    [ "$(code -H 'Accept: text/csv' --data-binary '{"inertia":{}}' "$BASE/v1/plan")" = "422 application/problem+json" ] &&
        [ "$(code -H 'Accept: image/svg+xml' --data-binary '{' "$BASE/v1/plan?format=svg")" = "400 application/problem+json" ]
}
check "problem documents stay JSON whatever was asked" problems_stay_json
/usr/bin/python3 "$TOP/tests/formats/check.py" "$BIN" >"$TMP/py" 2>&1
py_rc=$?
cat "$TMP/py"
check "every CSV parses to exactly the JSON's numbers; every SVG is well-formed and maps back" test $py_rc -eq 0
stop_server
finish formats
