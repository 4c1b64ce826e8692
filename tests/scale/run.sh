#!/usr/bin/env bash
# run.sh - scale-out without containers: three `syncplan serve` on loopback behind Debian's nginx,
# configured by docker/nginx/syncplan.conf.template (the compose file's own); the curl suite
# through nginx; then a bounded wrk load during which one replica is killed with SIGKILL and
# restarted: no request may fail, and every replica's /metrics must show it served.
set -u
BIN=${1:?usage: run.sh path/to/syncplan}
top=$(cd "$(dirname "$0")/../.." && pwd)
. "$top/tests/lib.sh"
suite_begin
tmp=$TEST_TMP
secs=${SCALE_SECONDS:-12}
pids=()
nginx_pid=
cleanup() {
    [ -n "$nginx_pid" ] && kill "$nginx_pid" 2>/dev/null
    for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
    wait 2>/dev/null
    suite_cleanup
}
trap cleanup EXIT

ports=($(free_port) $(free_port) $(free_port))
start_replica() { # index
    "$BIN" serve --port "${ports[$1]}" --threads 1 --log-level warn >/dev/null 2>"$tmp/replica$1.log" &
    pids[$1]=$!
    wait_ready "http://127.0.0.1:${ports[$1]}"
}
for i in 0 1 2; do
    start_replica $i || { echo "scale: replica $i did not start"; exit 1; }
done

nginx_port=$(free_port)
NGINX_LISTEN="127.0.0.1:$nginx_port" SYNCPLAN_1="127.0.0.1:${ports[0]}" SYNCPLAN_2="127.0.0.1:${ports[1]}" \
    SYNCPLAN_3="127.0.0.1:${ports[2]}" envsubst '$NGINX_LISTEN $SYNCPLAN_1 $SYNCPLAN_2 $SYNCPLAN_3' \
    <"$top/docker/nginx/syncplan.conf.template" >"$tmp/syncplan.conf"
# nginx's workers drop root: they must reach the temporary directories for large bodies
chmod 755 "$tmp"
mkdir -p "$tmp/nginx"
chmod 777 "$tmp/nginx"
cat >"$tmp/nginx.conf" <<CONF
daemon off;
worker_processes 1;
pid $tmp/nginx.pid;
error_log $tmp/nginx-error.log warn;
events { worker_connections 1024; }
http {
    access_log off;
    client_body_temp_path $tmp/nginx/body;
    proxy_temp_path $tmp/nginx/proxy;
    fastcgi_temp_path $tmp/nginx/fastcgi;
    uwsgi_temp_path $tmp/nginx/uwsgi;
    scgi_temp_path $tmp/nginx/scgi;
    include $tmp/syncplan.conf;
}
CONF
nginx -p "$tmp/nginx" -c "$tmp/nginx.conf" &
nginx_pid=$!
base="http://127.0.0.1:$nginx_port"
check "nginx answers for the replicas" wait_ready "$base"
check "the curl suite through nginx" env SYNCPLAN_URL="$base" SYNCPLAN_PROXIED=1 "$top/tests/http/routes.sh" "$BIN"

# The bounded load: wrk for $secs s; replica 2 is killed at a quarter and restarted at half.
cat >"$tmp/post.lua" <<'LUA'
local f = assert(io.open(os.getenv("BODY_FILE"), "rb"))
wrk.body = f:read("*a"); f:close()
wrk.method = "POST"; wrk.path = "/v1/plan"; wrk.headers["Content-Type"] = "application/json"
LUA
/usr/bin/python3 -c 'import json; print(json.dumps({"inertia":{"sleeve":0.05,"ring":0.001,"gear":0.01},"speed":{"omega":100,"ring_ratio":1.2,"gear_step":1.5},"loads":{"vehicle":[5,{"type":"harmonic","amplitude":8,"angular_frequency":150}],"drag":1,"control":60},"samples":11}))' >"$tmp/plan.json"
BODY_FILE="$tmp/plan.json" wrk -t1 -c32 -d"${secs}s" --latency -s "$tmp/post.lua" "$base" >"$tmp/wrk.txt" 2>&1 &
wrk_pid=$!
sleep "$(awk -v s="$secs" 'BEGIN {print s / 4}')"
kill -KILL "${pids[1]}"
wait "${pids[1]}" 2>/dev/null
echo "killed replica 2 at $(date +%T)"
sleep "$(awk -v s="$secs" 'BEGIN {print s / 4}')"
start_replica 1 && echo "restarted replica 2 at $(date +%T)"
wait "$wrk_pid"
sed -n '/Latency Distribution/,/Requests\/sec/p;/Socket errors/p;/Non-2xx/p;/requests in/p' "$tmp/wrk.txt"
no_failures() {
    ! grep -Eq 'Socket errors|Non-2xx' "$tmp/wrk.txt" && grep -Eq '^ +[0-9]+ requests in' "$tmp/wrk.txt"
}
check "no request failed while a replica was killed and restarted" no_failures
served() {
    local i n
    for i in 0 1 2; do
        n=$(curl -s "http://127.0.0.1:${ports[$i]}/metrics" |
            sed -n 's/^syncplan_requests_total{route="\/v1\/plan",status="200"} //p')
        echo "replica $((i + 1)): $n plans since its start"
        [ "${n:-0}" -gt 0 ] || return 1
    done
}
check "every replica's /metrics shows it served (the restarted one too)" served
cat "$tmp/out"
retried=$(grep -c 'upstream' "$tmp/nginx-error.log" 2>/dev/null || true)
echo "nginx logged $retried upstream errors, each retried on another replica"
suite_end scale
