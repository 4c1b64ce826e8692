#!/usr/bin/env bash
# run.sh - the syncplan CLI as users call it: every example, bad requests, bad usage, limits.
set -u
bin=${1:?usage: run.sh path/to/syncplan}
here=$(cd "$(dirname "$0")" && pwd)
examples="$here/../../api/examples"
. "$here/../lib.sh"
suite_begin
tmp=$TEST_TMP
trap suite_cleanup EXIT


# Every example is answered with exit 0, one JSON value ending in a newline, in the contract's shape.
shape_plan='has("t_s") and has("t_s_static") and has("impulse") and has("speed_final") and has("split")
  and (.torques.sleeve_ring|has("mean") and has("min") and has("max") and has("rms"))
  and (.torques.ring_gear|has("rms")) and (.comfort|has("mean") and has("max"))
  and (.friction_work|has("sleeve_ring") and has("ring_gear"))
  and (.peak_friction_power|has("sleeve_ring") and has("ring_gear"))
  and (.check|has("speed_residual")) and (.warnings|type == "array")'
# the coupled model's plan: its own members (api/README.md, "The coupled model")
shape_coupled='has("t_s") and (.lock_up == "crossing" or .lock_up == "touch") and has("speed_final")
  and (.torques.sleeve_ring|has("mean")) and (.torques.ring_gear|has("mean") and has("max"))
  and (.cone.friction|has("start") and has("at_sync")) and (.cone.hold|has("holds"))
  and (.check|has("momentum_residual") and has("energy_residual")) and (.warnings|type == "array")
  and (.actuation.thermal.surface_temperature == null or (.actuation.thermal.surface_temperature.peak
       >= .actuation.thermal.bulk_temperature.start))'
solve_example() {
    local f=$1 ep
    ep=$(endpoint_of "$f")
    "$bin" solve "$ep" "$f" >"$tmp/ans" || { echo "exit $? for $f"; return 1; }
    [ "$(tail -c1 "$tmp/ans" | od -An -c | tr -d ' ')" = '\n' ] || { echo "no final newline"; return 1; }
    jq -e . "$tmp/ans" >/dev/null || return 1
    case $ep in
        plan) jq -e "if .dynamics == \"coupled\" then $shape_coupled else $shape_plan end" "$tmp/ans" >/dev/null ;;
        pareto) jq -e 'has("admissible") and has("t_s_min") and (.paper_optimum|has("admissible"))
                       and (.optimum|has("on_bound")) and (.front.control|length) == (.front.t_s|length)' "$tmp/ans" >/dev/null ;;
        sweep) jq -e '(.axes|length) >= 1 and (.t_s|type == "array") and (.no_root|type == "number")' "$tmp/ans" >/dev/null ;;
        batch) jq -e --arg s "$shape_plan" '.results|length > 0 and all(.[]; (.status == 200 and (.plan|has("t_s")))
                       or (.status == 422 and (.error|has("type"))))' "$tmp/ans" >/dev/null ;;
        inverse) jq -e '(.scale >= 0) and (.t_s <= .target.t_s * (1 + 1e-9)) and (.plan.t_s == .t_s)
                       and (.reached_early|type == "boolean")' "$tmp/ans" >/dev/null ;;
        tolerance) jq -e '(.t_s.min <= .t_s.percentiles.p50) and (.t_s.percentiles.p50 <= .t_s.max)
                       and ((.samples.t_s|length) == .count)
                       and (.linear == null or (.linear.parameters|length) >= 1)
                       and ((.t_s.histogram.counts|add) == .t_s.samples)' "$tmp/ans" >/dev/null ;;
        gearbox) jq -e '(.rows|length) == .counts.rows and (.rows|length) > 0 and (.speeds|length) > 1
                       and all(.rows[]; (.status == 200 and (.t_s > 0)) or (.status == 422 and (.error|has("type"))))
                       and (.worst.overall|has("t_s")) and (.warnings|type == "array")' "$tmp/ans" >/dev/null ;;
        shift) jq -e '(.outcome | IN("engaged", "clash", "not_engaged")) and (.phases | length >= 1)
                       and ([.phases[].phase] == [range(1; (.phases | length) + 1)])
                       and (.shift_time == .phases[-1].end) and (.warnings|type == "array")
                       and ((.outcome == "engaged") == (.phases[-1].x_end == .phases[-1].x_end and
                            ([.warnings[].code] | index("not_engaged") | not)))' "$tmp/ans" >/dev/null ;;
        optimize) jq -e 'if has("front") then .feasible and .complete and (.count == (.front|length))
                       and (.count >= 2) and ([.front[].objectives[1]] == ([.front[].objectives[1]]|sort|reverse))
                       and ([.front[].objectives[0]] == ([.front[].objectives[0]]|sort))
                       else .feasible and (.objective.value <= .objective.before) and (.optimum|has("optimize")|not)
                       and all(.constraints[]; .met) and (.runs_made == .runs)
                       and ((.variables|length) == (.gradient|length)) end' "$tmp/ans" >/dev/null ;;
        *) echo "no shape check for endpoint $ep"; false ;;
    esac
}
for f in "$examples"/*.json; do
    check "example $(basename "$f")" solve_example "$f"
done

# Every row of a gearbox's matrix is /v1/plan's answer to the request built by hand for it: the
# train's kinematics, inertias, viscosity and drag computed independently (SciPy's quad).
check "gearbox rows equal /v1/plan of the requests built by hand" \
    /usr/bin/python3 "$here/gearbox_rows.py" "$bin" "$examples"/gearbox-*.json

# Standard input gives the same bytes as the file.
same_stdin() { cmp <("$bin" solve plan "$examples/plan.json") <("$bin" solve plan <"$examples/plan.json"); }
check "stdin equals file" same_stdin
same_dash() { cmp <("$bin" solve plan "$examples/plan.json") <("$bin" solve plan - <"$examples/plan.json"); }
check "- reads stdin" same_dash

# The example plan: eq. (20) and the final speeds, computed here independently with jq.
eq20() {
    "$bin" solve plan "$examples/plan.json" | jq -e '
      (100 * (0.05 * 0.5 + 0.001 * 0.3) / (60 - 5 - 1)) as $ts
      | (.t_s - $ts | fabs) < 1e-16 and .speed_final == 150
      and (.trajectory.speed.sleeve[-1] - 150 | fabs) < 1e-12
      and (.trajectory.speed.ring[-1] - 150 | fabs) < 1e-12
      and .trajectory.t[-1] == .t_s and (.trajectory.t | length) == 5' >/dev/null
}
check "example plan follows eq. (20)" eq20

# A bad request prints its problem document and exits 1, naming every problem.
bad_request() {
    local out rc
    out=$(echo '{"inertia":{"sleeve":-1,"ring":0.001,"gear":0.01},"speed":{"omega":100,"ring_ratio":2,"gear_step":1.5},"loads":{"vehicle":5,"drag":1,"control":60},"colour":"red"}' | "$bin" solve plan)
    rc=$?
    [ $rc -eq 1 ] || { echo "exit $rc"; return 1; }
    echo "$out" | jq -e '.status == 422 and .type == "/problems/invalid-request"
        and ([.errors[].pointer] | sort) == ["/colour", "/inertia/sleeve", "/speed/gear_step"]' >/dev/null
}
check "bad request: 422 with every pointer, exit 1" bad_request
malformed() {
    local out rc
    out=$(printf '{"inertia": }' | "$bin" solve plan)
    rc=$?
    [ $rc -eq 1 ] && echo "$out" | jq -e '.status == 400 and (.detail | test("byte 12"))' >/dev/null
}
check "malformed JSON: 400 naming the byte, exit 1" malformed
too_big() {
    local out rc
    out=$(head -c 1100000 /dev/zero | tr '\0' ' ' | "$bin" solve plan)
    rc=$?
    [ $rc -eq 1 ] && echo "$out" | jq -e '.status == 413' >/dev/null
}
check "body over 1 MiB: 413, exit 1" too_big

# The server's limits come from the same SYNCPLAN_* variables, so solve and serve answer alike.
env_limits() {
    local out rc
    out=$(SYNCPLAN_MAX_SAMPLES=10 "$bin" solve plan "$examples/vibration-phase0.json")
    rc=$?
    [ $rc -eq 1 ] && echo "$out" | jq -e '.status == 422 and .errors[0].pointer == "/samples"
        and (.errors[0].detail | test("10"))' >/dev/null &&
        SYNCPLAN_MAX_SAMPLES=1000 "$bin" solve plan "$examples/vibration-phase0.json" >/dev/null
}
check "SYNCPLAN_MAX_SAMPLES bounds solve like serve" env_limits
env_bad() {
    local rc
    SYNCPLAN_MAX_SAMPLES=lots "$bin" solve plan "$examples/plan.json" >/dev/null 2>"$tmp/e"
    rc=$?
    [ $rc -eq 2 ] && grep -q "SYNCPLAN_MAX_SAMPLES" "$tmp/e"
}
check "a bad SYNCPLAN_* value: exit 2 naming it" env_bad
# Problem types resolve: every type the code can answer with has a page (GET /problems/<name>).
problem_pages() {
    local t
    for t in $(grep -rhoE '"/problems/[a-z-]+' "$here/../../api" "$here/../../service" | sort -u | cut -c12-); do
        grep -q "{\"$t\"" "$here/../../api/problems/api_problem_pages.c" || { echo "no page for $t"; return 1; }
    done
}
check "every problem type in the code has a page" problem_pages

# Bad usage exits 2 with a usage line on stderr; help and version exit 0.
usage_exit() {
    local rc
    "$bin" "$@" >/dev/null 2>"$tmp/usage"
    rc=$?
    [ $rc -eq 2 ] && grep -q "usage: syncplan" "$tmp/usage"
}
check "no arguments: usage, exit 2" usage_exit
check "unknown command: usage, exit 2" usage_exit frobnicate
check "unknown endpoint: usage, exit 2" usage_exit solve planets
check "too many arguments: usage, exit 2" usage_exit solve plan a b
missing_file() {
    local rc
    "$bin" solve plan /nonexistent/request.json >/dev/null 2>"$tmp/e"
    rc=$?
    [ $rc -eq 2 ] && grep -q "cannot open" "$tmp/e"
}
check "missing file: exit 2" missing_file
check "--help exits 0" bash -c "'$bin' --help | grep -q 'syncplan solve'"
# Each help is complete: every endpoint, --format, and every flag the server takes (those of the
# README's configuration table, which routes.sh holds to the server's log of its settings).
ENDPOINTS="plan pareto sweep batch inverse tolerance gearbox optimize"
help_names_every_endpoint() {
    local ep
    "$bin" --help >"$tmp/h1" && "$bin" solve --help >"$tmp/h2" && "$bin" serve --help >"$tmp/h3" || return 1
    grep -q -- "--format json|csv|svg|bundle" "$tmp/h1" && grep -q -- "--format json|csv|svg|bundle" "$tmp/h2" ||
        { echo "no --format json|csv|svg|bundle"; return 1; }
    for ep in $ENDPOINTS; do
        grep -qw "$ep" "$tmp/h2" || { echo "solve --help: no $ep"; return 1; }
        grep -q "/v1/$ep" "$tmp/h3" || { echo "serve --help: no /v1/$ep"; return 1; }
    done
}
check "syncplan --help, solve --help and serve --help name every endpoint and --format" help_names_every_endpoint
serve_help_has_every_flag() {
    local flag
    "$bin" serve --help >"$tmp/h3" || return 1
    for flag in $(sed -n 's/^| `\(--[a-z-]*\)`.*/\1/p' "$here/../../README.md"); do
        grep -q -- "$flag " "$tmp/h3" || { echo "serve --help lacks $flag"; return 1; }
    done
    for flag in $(sed -n 's/^  \(--[a-z-]*\) .*/\1/p' "$tmp/h3"); do
        grep -q "^| \`$flag\`" "$here/../../README.md" || { echo "the README's table lacks $flag"; return 1; }
    done
}
check "serve --help and the README's configuration table list the same flags" serve_help_has_every_flag
# Flags go before or after the endpoint and the file, as --flag VALUE or --flag=VALUE; -- ends them.
flags_anywhere() {
    local want
    want=$("$bin" solve --format csv plan "$examples/plan.json") || return 1
    cmp <(echo "$want") <("$bin" solve plan --format csv "$examples/plan.json") &&
        cmp <(echo "$want") <("$bin" solve plan "$examples/plan.json" --format=csv) &&
        cmp <(echo "$want") <("$bin" solve --peak-memory plan "$examples/plan.json" --format csv 2>/dev/null) &&
        cmp <(echo "$want") <("$bin" solve plan --format csv -- "$examples/plan.json") &&
        [ "$(head -c 1 <<<"$want")" != "{" ]
}
check "solve: flags before or after ENDPOINT and FILE, --flag=VALUE, --" flags_anywhere
# --threads as documented: the same bytes on 1 and 2 threads; a bad value names the flag.
solve_threads() {
    cmp <("$bin" solve batch --threads 1 "$examples/batch.json") <("$bin" solve batch "$examples/batch.json" --threads=2) &&
        ! "$bin" solve --threads lots plan "$examples/plan.json" >/dev/null 2>"$tmp/e" && grep -q -- "--threads" "$tmp/e" &&
        "$bin" solve --help | grep -q -- "--threads N"
}
check "solve --threads N: accepted, same bytes, a bad value named" solve_threads
check "solve: unknown flag, usage, exit 2" usage_exit solve --colour plan
# --format bundle: the server's ?format=bundle answer byte for byte, every example and a refusal
bundle_as_served() {
    local pid port f ep rc=0
    "$bin" serve --port 0 >"$tmp/serve.out" 2>"$tmp/serve.log" &
    pid=$!
    port=$(listening_port "$tmp/serve.out" "$pid") && wait_ready "http://127.0.0.1:$port" ||
        { kill "$pid" 2>/dev/null; echo "the server did not start"; return 1; }
    printf '{"inertia":{}}' >"$tmp/bad.json"
    for f in "$examples"/*.json "$tmp/bad.json"; do
        ep=$(endpoint_of "$f")
        [ "$f" = "$tmp/bad.json" ] && ep=plan
        curl -s -o "$tmp/served" -H 'Content-Type: application/json' --data-binary @"$f" \
            "http://127.0.0.1:$port/v1/$ep?format=bundle"
        "$bin" solve --format bundle "$ep" "$f" >"$tmp/solved"
        [ $? -eq "$([ "$f" = "$tmp/bad.json" ] && echo 1 || echo 0)" ] || { echo "$(basename "$f"): exit status"; rc=1; break; }
        cmp -s "$tmp/served" "$tmp/solved" || { echo "$(basename "$f"): solve's bundle differs from the server's"; rc=1; break; }
        # and it is the bundle: the three forms solve gives one by one
        [ "$f" = "$tmp/bad.json" ] || { jq -j .svg "$tmp/solved" | cmp -s - <("$bin" solve --format svg "$ep" "$f") &&
            jq -j .csv "$tmp/solved" | cmp -s - <("$bin" solve --format csv "$ep" "$f"); } ||
            { echo "$(basename "$f"): the bundle's svg or csv is not solve's"; rc=1; break; }
    done
    grep -q '"status":422' "$tmp/solved" || { echo "the refusal is not its problem document"; rc=1; }
    kill "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    return $rc
}
check "solve --format bundle: the server's ?format=bundle bytes, every example, and a refusal" bundle_as_served
check "solve: --format without a value, exit 2" bash -c "'$bin' solve plan --format; [ \$? -eq 2 ]"
# Every command's --help exits 0 and says what it does; health takes --port=PORT too.
every_help() {
    local c
    for c in serve solve health; do
        "$bin" $c --help >"$tmp/h" || { echo "$c --help: exit $?"; return 1; }
        grep -q "^usage: syncplan $c" "$tmp/h" && [ "$(wc -l <"$tmp/h")" -ge 5 ] || { echo "$c --help is short"; return 1; }
    done
    "$bin" health --help | grep -q -- "--port" && "$bin" --help | grep -q "health --help"
}
check "serve, solve and health --help: exit 0, complete" every_help
check "health --port=abc: usage, exit 2" usage_exit health --port=abc
check "--version exits 0" bash -c "'$bin' --version | grep -Eq '^syncplan [0-9]+\.[0-9]+\.[0-9]+$'"

suite_end cli
