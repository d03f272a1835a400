#!/usr/bin/python3
"""The container path without a Docker engine: docker/Dockerfile and docker/compose.yaml hold
together with the repository (every COPY source exists, both stages install through
scripts/setup, the runtime runs as a non-root user with a /data volume and a /healthz
HEALTHCHECK), the compose file parses (and passes `docker-compose config` where that CLI is
installed), and its e2e service runs tests/e2e/run.sh against the server service by URL with
options the script accepts.

Usage: check_docker_files.py REPO_ROOT"""
import pathlib
import re
import shutil
import subprocess
import sys

import yaml

root = pathlib.Path(sys.argv[1])
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


dockerfile = (root / "docker" / "Dockerfile").read_text()
lines = [l.strip() for l in dockerfile.replace("\\\n", " ").splitlines() if l.strip() and not l.strip().startswith("#")]
stages = [l for l in lines if l.startswith("FROM ")]
check(len(stages) >= 2 and all(s.split()[1] == "debian:bookworm-slim" for s in stages),
      f"multi-stage on debian:bookworm-slim ({stages})")
runs = [l for l in lines if l.startswith("RUN ")]
check(sum("scripts/setup" in r for r in runs) >= 2, "both stages install through scripts/setup")
check(any("--packages-only" in r for r in runs), "the runtime stage installs the packages only")
for l in lines:
    if l.startswith("COPY ") and "--from=" not in l:
        for src in l.split()[1:-1]:
            check((root / src).exists() or src == ".", f"COPY source {src} exists")
users = [l.split()[1] for l in lines if l.startswith("USER ")]
check(bool(users) and users[-1] not in ("root", "0"), f"runs as a non-root user ({users})")
check(any(l.startswith("VOLUME") and "/data" in l for l in lines), "the data folder is a volume")
check(any(l.startswith("HEALTHCHECK") and "/healthz" in l for l in lines), "a HEALTHCHECK on /healthz")
check(any(l.startswith("CMD") and "mimicd" in l for l in lines), "the image starts mimicd")
check("MIMIC_NATIVE=OFF" in dockerfile, "the image's binaries are portable (no -march=native)")

setup = (root / "scripts" / "setup").read_text()
check("--packages-only" in setup, "scripts/setup knows --packages-only")

compose_text = (root / "docker" / "compose.yaml").read_text()
compose = yaml.safe_load(compose_text)
services = compose.get("services", {})
check({"server", "e2e"} <= set(services), f"services server and e2e ({sorted(services)})")
server, e2e = services.get("server", {}), services.get("e2e", {})
check(server.get("build", {}).get("dockerfile") == "docker/Dockerfile", "server builds docker/Dockerfile")
check(e2e.get("depends_on", {}).get("server", {}).get("condition") == "service_healthy", "e2e waits for a healthy server")
command = e2e.get("command", [])
check(any(str(c).endswith("tests/e2e/run.sh") for c in command), "e2e runs tests/e2e/run.sh")
if "--server" in command:
    check(command[command.index("--server") + 1] == "http://server:8080", "e2e targets the server service by URL")
else:
    check(False, "e2e passes --server")
script = (root / "tests" / "e2e" / "run.sh").read_text()
accepted = set(re.findall(r"^\s+(--[a-z-]+)\)", script, re.M))
given = {c for c in command if str(c).startswith("--")}
check(given <= accepted, f"run.sh accepts the options compose passes ({sorted(given)} within {sorted(accepted)})")

cli = shutil.which("docker-compose")
if cli:
    r = subprocess.run([cli, "-f", str(root / "docker" / "compose.yaml"), "config", "-q"], capture_output=True, text=True)
    check(r.returncode == 0, f"docker-compose config accepts the file ({r.stderr.strip()[:200]})")
else:
    print("note docker-compose is not installed here: the file was checked structurally only")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
