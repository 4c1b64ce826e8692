#!/usr/bin/env bash
# base-image.sh - makes docker.io/library/debian:bookworm-slim locally (no registry can be pulled
# here): debootstrap --variant=minbase into build/rootfs, then podman import. Skipped if present.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
export CONTAINERS_CONF="$top/docker/podman/containers.conf"
image=docker.io/library/debian:bookworm-slim
if podman image exists "$image"; then
    exit 0
fi
rootfs="$top/build/rootfs"
rm -rf "$rootfs"
mkdir -p "$rootfs"
echo "base image: debootstrap bookworm (about a minute)" >&2
debootstrap --variant=minbase bookworm "$rootfs" >"$top/build/debootstrap.log" 2>&1 ||
    { tail -20 "$top/build/debootstrap.log" >&2; exit 1; }
tar -C "$rootfs" -c . | podman import - "$image" >/dev/null
rm -rf "$rootfs"
