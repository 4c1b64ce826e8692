#!/usr/bin/env bash
# run.sh - validates the Kubernetes manifests of docker/k8s against the Kubernetes schemas.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
modules=$("$top/tests/openapi/install.sh")
NODE_PATH="$modules/node_modules" node "$top/tests/k8s/validate.mjs" "$top/docker/k8s"
