# The paper's experiment in containers: `server` runs mimicd (the runtime image, published on
# 127.0.0.1:8080), `e2e` runs tests/e2e/run.sh against it by URL once its readiness check passes
# (the e2e image: the runtime image plus python3/rosbag/sqlite3; the same script CI runs natively):
#   docker compose -f docker/compose.yaml up --build --exit-code-from e2e
# The scale-out profile: PostgreSQL (`db`), two mimicd replicas sharing it and one recordings
# volume, nginx in front of them (`balancer`, on 127.0.0.1:8081), and the same e2e against it:
#   docker compose -f docker/compose.yaml --profile scale-out up --build --exit-code-from e2e-scale-out \
#     db server-1 server-2 balancer e2e-scale-out
# scripts/container-e2e runs both with plain `podman run` or `docker run` (host networking), and
# cleans up after itself (docs/containers.md).
services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    image: mimic:latest
    ports:
      - "127.0.0.1:8080:8080"
    environment:
      MIMIC_ALLOWED_HOSTS: server  # writes addressed to this name (docs/reliability.md#hostile-input)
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

  # --- the scale-out profile ------------------------------------------------------------------
  db:
    profiles: [scale-out]
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: database
    image: mimic-database:latest
    environment:
      MIMIC_DB_PASSWORD: mimic-example  # an example: set your own
    volumes:
      - mimic-db:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD", "pg_isready", "-q", "-h", "127.0.0.1", "-U", "mimic", "-d", "mimic"]
      interval: 2s
      timeout: 3s
      retries: 30
  server-1: &replica
    profiles: [scale-out]
    image: mimic:latest
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    environment:
      MIMIC_DATABASE: postgresql://mimic:mimic-example@db:5432/mimic
      MIMIC_RECORDINGS_DIR: /recordings
      MIMIC_ALLOWED_HOSTS: balancer  # nginx passes the Host its clients used
    volumes:
      - mimic-recordings:/recordings
    depends_on:
      db:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/readyz"]
      interval: 5s
      timeout: 3s
      retries: 20
  server-2: *replica
  balancer:
    profiles: [scale-out]
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: balancer
    image: mimic-balancer:latest
    environment:
      MIMIC_UPSTREAMS: "server-1:8080 server-2:8080"
    ports:
      - "127.0.0.1:8081:8080"
    depends_on:
      server-1:
        condition: service_healthy
      server-2:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/readyz"]
      interval: 2s
      timeout: 3s
      retries: 20
  e2e-scale-out:
    profiles: [scale-out]
    image: mimic-e2e:latest
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: e2e
    depends_on:
      balancer:
        condition: service_healthy
    environment:
      MIMIC_E2E_TIMEOUT: "1200"
    command: ["bash", "/opt/mimic/tests/e2e/run.sh", "--server", "http://balancer:8080",
              "--mimic", "/usr/local/bin/mimic", "--mimicd", "/usr/local/bin/mimicd"]
volumes:
  mimic-data:
  mimic-db:
  mimic-recordings:
