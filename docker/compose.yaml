# The paper's experiment in containers: `server` runs mimicd (the runtime image, published on
# 127.0.0.1:8080), `e2e` runs tests/e2e/run.sh against it by URL once its readiness check passes
# (the e2e image: the runtime image plus python3/rosbag/sqlite3; the same script CI runs natively):
#   docker compose -f docker/compose.yaml up --build --exit-code-from e2e
# scripts/container-e2e does the same with plain `podman run` or `docker run` (host networking),
# and cleans up after itself.
services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    image: mimic:latest
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - mimic-data:/data
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
  e2e:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: e2e
    image: mimic-e2e:latest
    depends_on:
      server:
        condition: service_healthy
    environment:
      MIMIC_E2E_TIMEOUT: "1200"
    command: ["bash", "/opt/mimic/tests/e2e/run.sh", "--server", "http://server:8080",
              "--mimic", "/usr/local/bin/mimic", "--mimicd", "/usr/local/bin/mimicd"]
volumes:
  mimic-data:
