# Mimic in a container: mimicd, mimic and the MediaPipe Hands models on Debian bookworm.
# Every stage installs through scripts/setup, the same path CI takes (one package list).
#   docker build -f docker/Dockerfile -t mimic .                       (from the repository root)
#   docker build -f docker/Dockerfile --target e2e -t mimic-e2e .      (+ what tests/e2e/run.sh uses)
#   --target database / --target balancer: the scale-out profile's PostgreSQL and nginx
#   docker run -p 127.0.0.1:8080:8080 -v mimic-data:/data mimic
# scripts/container-e2e builds both and runs the paper's experiment in them, with podman or Docker.
#
# The base image, in one place. By name and tag here (a registry may not answer: then
# scripts/container-e2e makes debian:bookworm-slim locally with debootstrap); scripts/container-e2e
# pins it by digest when it pulls (--build-arg BASE_IMAGE=debian:bookworm-slim@sha256:...).
ARG BASE_IMAGE=debian:bookworm-slim

# --- build: the full package list, the models (npm), a release build for any x86-64 ---------------
FROM ${BASE_IMAGE} AS build
# npm's CA file when the machine's npm needs one (scripts/container-e2e mounts the one file for the
# build and passes its path here); unset otherwise.
ARG NPM_CONFIG_CAFILE
WORKDIR /src
# The packages first, in a layer of their own: a change to the sources rebuilds from here on,
# without apt (the layer changes only with scripts/setup). No tests are built here, so no browser.
COPY scripts/setup scripts/setup
RUN MIMIC_CMAKE_ARGS="-DBUILD_TESTING=OFF" scripts/setup --packages-only \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends nodejs npm >/dev/null
COPY . .
RUN rm -rf build models data \
 && MIMIC_PRESET=release MIMIC_CMAKE_ARGS="-DMIMIC_NATIVE=OFF -DMIMIC_MODELS_DIR=/opt/mimic/models -DBUILD_TESTING=OFF -DMIMIC_BUILD_BENCH=OFF" scripts/setup \
 && rm -rf /var/lib/apt/lists/*

# --- base: runtime libraries only (scripts/setup --runtime-packages-only), binaries, models --------
FROM ${BASE_IMAGE} AS base
COPY scripts/setup /opt/mimic/scripts/setup
RUN cd /opt/mimic && scripts/setup --runtime-packages-only && rm -rf /var/lib/apt/lists/* \
 && useradd --system --create-home --uid 10001 mimic && mkdir -p /data /recordings && chown mimic /data /recordings
COPY --from=build /src/build/release/server/mimicd /src/build/release/client/mimic /usr/local/bin/
COPY --from=build /src/models /opt/mimic/models
RUN mimicd --version && mimic --version
WORKDIR /home/mimic
ENV MIMIC_MODELS_DIR=/opt/mimic/models MIMIC_DATA_DIR=/data MIMIC_ADDRESS=0.0.0.0 MIMIC_PORT=8080
VOLUME /data
EXPOSE 8080
# Readiness, not liveness: /readyz answers 200 once the database answers and 503 while draining.
HEALTHCHECK --interval=5s --timeout=3s --start-period=10s --retries=3 \
  CMD curl -fsS "http://127.0.0.1:${MIMIC_PORT:-8080}/readyz" || exit 1
USER mimic
CMD ["mimicd"]

# --- e2e: the runtime image plus what tests/e2e/run.sh uses (python3, rosbag, sqlite3) ------------
FROM base AS e2e
USER root
RUN cd /opt/mimic && scripts/setup --e2e-packages-only && rm -rf /var/lib/apt/lists/*
COPY tests/e2e /opt/mimic/tests/e2e
COPY tests/recording/write_bag.py /opt/mimic/tests/recording/write_bag.py
USER mimic
CMD ["bash", "/opt/mimic/tests/e2e/run.sh", "--mimic", "/usr/local/bin/mimic", "--mimicd", "/usr/local/bin/mimicd"]

# --- database: the scale-out profile's PostgreSQL (Debian's), a cluster made on an empty volume ----
FROM ${BASE_IMAGE} AS database
COPY scripts/setup /opt/mimic/scripts/setup
RUN cd /opt/mimic && scripts/setup --database-packages-only && rm -rf /var/lib/apt/lists/* \
 && mkdir -p /var/lib/postgresql/data && chown postgres /var/lib/postgresql/data && chmod 700 /var/lib/postgresql/data
COPY docker/database.sh /usr/local/bin/mimic-database
ENV PGDATA=/var/lib/postgresql/data MIMIC_DB_PORT=5432
VOLUME /var/lib/postgresql/data
EXPOSE 5432
HEALTHCHECK --interval=2s --timeout=3s --start-period=10s --retries=10 \
  CMD pg_isready -q -h 127.0.0.1 -p "${MIMIC_DB_PORT}" -U mimic -d mimic || exit 1
USER postgres
CMD ["mimic-database"]

# --- balancer: the scale-out profile's nginx in front of the mimicd replicas ---------------------
FROM ${BASE_IMAGE} AS balancer
COPY scripts/setup /opt/mimic/scripts/setup
RUN cd /opt/mimic && scripts/setup --balancer-packages-only && rm -rf /var/lib/apt/lists/*
COPY docker/balancer.sh /usr/local/bin/mimic-balancer
COPY docker/nginx.conf.in /etc/mimic/nginx.conf.in
ENV MIMIC_BALANCER_PORT=8080
EXPOSE 8080
# Ready when a replica behind it is (its /readyz, through nginx).
HEALTHCHECK --interval=2s --timeout=3s --start-period=5s --retries=10 \
  CMD curl -fsS "http://127.0.0.1:${MIMIC_BALANCER_PORT}/readyz" || exit 1
USER www-data
CMD ["mimic-balancer"]

# --- runtime (the default target): mimicd with runtime libraries only -----------------------------
FROM base AS runtime
