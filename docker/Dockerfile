# Mimic in a container: mimicd, mimic and the MediaPipe Hands models on debian:bookworm-slim.
# Both stages install through scripts/setup, the same path CI takes (one install path).
#   docker build -f docker/Dockerfile -t mimic .         (from the repository root)
#   docker run -p 8080:8080 -v mimic-data:/data mimic

# --- build: packages, the models (npm), a release build for any x86-64 (not -march=native) ----
FROM debian:bookworm-slim AS build
WORKDIR /src
COPY . .
RUN rm -rf build models data \
 && MIMIC_PRESET=release MIMIC_CMAKE_ARGS="-DMIMIC_NATIVE=OFF -DMIMIC_MODELS_DIR=/opt/mimic/models -DBUILD_TESTING=OFF -DMIMIC_BUILD_BENCH=OFF" scripts/setup \
 && rm -rf /var/lib/apt/lists/*

# --- runtime: the same packages (scripts/setup --packages-only), the binaries, the models --------
FROM debian:bookworm-slim AS runtime
COPY scripts/setup /opt/mimic/scripts/setup
RUN cd /opt/mimic && scripts/setup --packages-only && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/release/server/mimicd /src/build/release/client/mimic /usr/local/bin/
COPY --from=build /src/models /opt/mimic/models
# What the e2e service runs (tests/e2e/run.sh takes the server's URL).
COPY tests/e2e /opt/mimic/tests/e2e
COPY tests/recording/write_bag.py /opt/mimic/tests/recording/write_bag.py
RUN useradd --system --create-home --uid 10001 mimic && mkdir -p /data && chown mimic /data
USER mimic
WORKDIR /home/mimic
ENV MIMIC_MODELS_DIR=/opt/mimic/models MIMIC_DATA_DIR=/data MIMIC_ADDRESS=0.0.0.0 MIMIC_PORT=8080
VOLUME /data
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=10s --retries=3 \
  CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
CMD ["mimicd"]
