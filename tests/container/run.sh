#!/usr/bin/env bash
# run.sh - the image for real: build it with podman, run it, the curl suite against it, SIGTERM
# with requests in flight, then the compose file (three replicas behind nginx) and the suite
# through its nginx. Needs root (podman, debootstrap); `make container-test`.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cd "$top"
export CONTAINERS_CONF="$top/docker/podman/containers.conf"
. "$top/tests/lib.sh"
suite_begin
tmp=$TEST_TMP
ctr=syncplan-container-test
cleanup() {
    podman rm -f -t 0 "$ctr" >/dev/null 2>&1 || true
    podman-compose -f docker/compose.yaml -p syncplan-test down -t 5 >/dev/null 2>&1 || true
    suite_cleanup
}
trap cleanup EXIT
step() { echo "--- $* ($(date +%T))"; }

step "tools"
missing=()
for p in podman runc debootstrap podman-compose; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "installing ${missing[*]}"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null ||
        { apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null; }
fi
step "base image"
tests/container/base-image.sh
step "build localhost/syncplan"
start=$(date +%s)
podman build -q --format docker --pull=never --network host -f docker/Dockerfile -t localhost/syncplan:latest -t localhost/syncplan:0.1.0 . >/dev/null
podman build -q --format docker --pull=never --network host -t localhost/syncplan-nginx:latest docker/nginx >/dev/null
size=$(podman image inspect localhost/syncplan:latest --format '{{.Size}}')
base=$(podman image inspect docker.io/library/debian:bookworm-slim --format '{{.Size}}')
echo "built in $(( $(date +%s) - start )) s; image size: $(awk -v s="$size" -v b="$base" 'BEGIN {printf "%.1f MB, of which %.1f MB above the base image", s/1e6, (s-b)/1e6}')"

step "run the image"
podman run -d --name "$ctr" --read-only -p 127.0.0.1:18090:8080 localhost/syncplan:latest >/dev/null
check "the container becomes ready" wait_ready http://127.0.0.1:18090 200
check "it runs as a non-root user" bash -c "[ \"\$(podman exec $ctr sh -c 'id -u')\" = 10001 ]"
check "its HEALTHCHECK passes" podman healthcheck run "$ctr"
check "the curl suite against the container" env SYNCPLAN_URL=http://127.0.0.1:18090 tests/http/routes.sh build/syncplan
check "its answers validate against the OpenAPI document" env SYNCPLAN_URL=http://127.0.0.1:18090 tests/http/openapi.sh build/syncplan

step "SIGTERM with requests in flight"
/usr/bin/python3 tests/http/slow_batch.py >"$tmp/slow.json"
for i in 1 2 3; do
    curl -s -o "$tmp/slow$i.out" -w '%{http_code}' -H 'Content-Type: application/json' \
        --data-binary @"$tmp/slow.json" http://127.0.0.1:18090/v1/batch >"$tmp/slow$i.code" &
done
sleep 0.3
start=$(date +%s%N)
podman stop -t 30 "$ctr" >/dev/null
stop_ms=$(( ($(date +%s%N) - start) / 1000000 ))
wait
all_ok() { for i in 1 2 3; do grep -qx 200 "$tmp/slow$i.code" && jq -e ".results | length == 400" "$tmp/slow$i.out" >/dev/null || { echo "request $i: $(cat "$tmp/slow$i.code")"; return 1; }; done; }
check "every request in flight finishes with 200" all_ok
check "the container exits 0" bash -c "[ \"\$(podman inspect $ctr --format '{{.State.ExitCode}}')\" = 0 ]"
check "well inside the 30 s grace period (${stop_ms} ms)" test "$stop_ms" -lt 15000
podman logs "$ctr" 2>&1 | grep -q '"msg":"stopped","unfinished":0' && pass || fail "drained log line"

step "compose: three replicas behind nginx"
podman-compose -f docker/compose.yaml -p syncplan-test up -d >"$tmp/compose.log" 2>&1 || { cat "$tmp/compose.log"; exit 1; }
check "nginx answers" wait_ready http://127.0.0.1:18080 200
check "the curl suite through nginx" env SYNCPLAN_URL=http://127.0.0.1:18080 SYNCPLAN_PROXIED=1 tests/http/routes.sh build/syncplan
spread() { # every replica served part of 30 plans
    for i in $(seq 1 30); do curl -s -o /dev/null -H 'Content-Type: application/json' --data-binary @api/examples/plan.json http://127.0.0.1:18080/v1/plan; done
    for r in 1 2 3; do
        n=$(podman exec syncplan-test_syncplan-${r}_1 syncplan health >/dev/null 2>&1 && podman logs syncplan-test_syncplan-${r}_1 2>&1 | grep -c '"path":"/v1/plan"' || echo 0)
        [ "$n" -gt 0 ] || { echo "replica $r served none"; return 1; }
    done
}
check "nginx spreads requests over the three replicas" spread
podman-compose -f docker/compose.yaml -p syncplan-test down -t 10 >/dev/null 2>&1
suite_end container
