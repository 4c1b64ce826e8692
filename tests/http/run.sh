#!/usr/bin/env bash
# run.sh - every HTTP suite against one syncplan binary; fails when any fails.
set -u
bin=${1:?usage: run.sh path/to/syncplan}
here=$(cd "$(dirname "$0")" && pwd)
rc=0
for suite in routes cors shutdown auth openapi formats startup; do
    "$here/$suite.sh" "$bin" || rc=1
done
/usr/bin/python3 "$here/hostile.py" "$bin" || rc=1
# the serving layer's own promises; against an external server there is nothing to start
if [ -z "${SYNCPLAN_URL:-}" ]; then
    /usr/bin/python3 "$here/serving.py" "$bin" || rc=1
    /usr/bin/python3 "$here/serving_wire.py" "$bin" || rc=1
fi
exit $rc
