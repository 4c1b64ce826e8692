# Dockerfile - the syncplan image: built on Debian's -dev packages, run on their runtime libraries.
# Build from the repository root:  podman build -f docker/Dockerfile -t syncplan .
FROM debian:bookworm-slim AS build
RUN apt-get update \
 && apt-get install -y --no-install-recommends gcc make libc6-dev libmicrohttpd-dev libcjson-dev \
      libsundials-dev libnlopt-dev python3 \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY Makefile ./
COPY core core
COPY api api
COPY service service
RUN make NO_DEPS=1 -j"$(nproc)" build/syncplan && strip build/syncplan

FROM debian:bookworm-slim
ARG VERSION=0.1.0
RUN apt-get update \
 && apt-get install -y --no-install-recommends libmicrohttpd12 libcjson1 libsundials-cvodes6 libnlopt0 \
 && apt-get clean && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin \
 && useradd --uid 10001 --user-group --no-create-home --home-dir /nonexistent --shell /usr/sbin/nologin syncplan
COPY --from=build /src/build/syncplan /usr/local/bin/syncplan
LABEL org.opencontainers.image.title="syncplan" \
      org.opencontainers.image.description="Synchronization plans for gearbox synchronizers over HTTP" \
      org.opencontainers.image.version="${VERSION}" \
      org.opencontainers.image.licenses="MIT" \
      org.opencontainers.image.base.name="docker.io/library/debian:bookworm-slim"
USER 10001:10001
ENV SYNCPLAN_BIND=0.0.0.0 SYNCPLAN_PORT=8080
EXPOSE 8080
STOPSIGNAL SIGTERM
HEALTHCHECK --interval=10s --timeout=3s --start-period=3s --retries=3 CMD ["/usr/local/bin/syncplan", "health"]
ENTRYPOINT ["/usr/local/bin/syncplan"]
CMD ["serve"]
