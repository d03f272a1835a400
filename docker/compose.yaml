# The paper's experiment in containers: `server` runs mimicd, `e2e` runs tests/e2e/run.sh
# against it by URL (the same script CI runs natively):
#   docker compose -f docker/compose.yaml up --build --exit-code-from e2e
services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: mimic:latest
    volumes:
      - mimic-data:/data
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/healthz"]
      interval: 5s
      timeout: 3s
      retries: 20
  e2e:
    image: mimic:latest
    depends_on:
      server:
        condition: service_healthy
    environment:
      MIMIC_E2E_TIMEOUT: "1200"
    command: ["bash", "/opt/mimic/tests/e2e/run.sh", "--server", "http://server:8080",
              "--mimic", "/usr/local/bin/mimic", "--mimicd", "/usr/local/bin/mimicd"]
volumes:
  mimic-data:
