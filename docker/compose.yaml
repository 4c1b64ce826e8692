# compose.yaml - three identical syncplan replicas behind nginx, published on 127.0.0.1:18080.
#   podman-compose -f docker/compose.yaml up -d     (or: docker compose -f docker/compose.yaml up -d)
x-syncplan: &syncplan
  image: localhost/syncplan:latest
  build:
    context: ..
    dockerfile: docker/Dockerfile
  environment:
    SYNCPLAN_BIND: 0.0.0.0
    SYNCPLAN_PORT: "8080"
    SYNCPLAN_DRAIN_TIMEOUT: "20"
  read_only: true
  stop_signal: SIGTERM
  stop_grace_period: 30s
  restart: unless-stopped

services:
  syncplan-1: *syncplan
  syncplan-2: *syncplan
  syncplan-3: *syncplan
  nginx:
    image: localhost/syncplan-nginx:latest
    build:
      context: nginx
    ports:
      - "127.0.0.1:18080:8080"
    depends_on:
      - syncplan-1
      - syncplan-2
      - syncplan-3
    restart: unless-stopped
