#!/usr/bin/env bash
# run.sh - runs the README's Python client against a fresh server and checks what it says: the
# plan's t_s is the server's, the sweep has 73 points and its plot was written.
BIN=${1:?usage: run.sh path/to/syncplan}
. "$(dirname "$0")/../http/lib.sh"
/usr/bin/python3 -c "import requests, matplotlib" 2>/dev/null ||
    { echo "clients: FAIL: python3-requests or python3-matplotlib is missing (tests/deps.sh installs them)" >&2; exit 1; }
start_server || exit 1
out="$TOP/build/clients"
mkdir -p "$out"
rm -f "$out/sweep-phase.png"
/usr/bin/python3 "$TOP/tests/clients/python_client.py" "$BASE" "$out" >"$TMP/said" 2>"$TMP/err"
rc=$?
cat "$TMP/said"
want=$(jq '.samples = 0' "$EXAMPLES/vibration-phase0.json" | "$BIN" solve plan | jq -r '.t_s')
check "the Python client runs" test $rc -eq 0
check "it prints the server's t_s" grep -q "t_s = $(printf '%.6f' "$want") s" "$TMP/said"
check "its sweep has 73 points and a plot" bash -c "grep -q '^73 points' '$TMP/said' && test -s '$out/sweep-phase.png'"
stop_server
finish clients
