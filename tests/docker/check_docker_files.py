#!/usr/bin/python3
"""The container path without a container engine: docker/Dockerfile and docker/compose.yaml hold
together with the repository (every COPY source exists, every stage is on the one pinned base
image and installs through scripts/setup, the runtime runs as a non-root user with a /data
volume and a /readyz HEALTHCHECK), the runtime stage's package list is runtime libraries only
and covers every library the built binaries link (readelf -d, dpkg -S), the compose file parses
(and passes `docker-compose config` where that CLI is installed), publishes the port, and its
e2e service runs tests/e2e/run.sh against the server service by URL with options the script
accepts; the scale-out profile (PostgreSQL, two replicas, nginx) holds together the same way.
scripts/container-e2e builds and runs the images for real (docs/containers.md).

Usage: check_docker_files.py REPO_ROOT [BINARY...] (the binaries of a build like the image's:
gcc, release; without them the package list is checked for headers and compilers only)"""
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
base_arg = [l for l in lines if l.startswith("ARG BASE_IMAGE=")]
check(base_arg == ["ARG BASE_IMAGE=debian:bookworm-slim"], f"the base image pinned in one ARG ({base_arg})")
names = {s.split()[3] for s in stages if len(s.split()) == 4}
check(len(stages) >= 2 and all(s.split()[1] in ["${BASE_IMAGE}", *names] for s in stages),
      f"multi-stage, every stage on the base image ({stages})")
check(bool(stages) and stages[-1].split()[-1] == "runtime", "the last (default) stage is runtime")
runs = [l for l in lines if l.startswith("RUN ")]
check(sum("scripts/setup" in r for r in runs) >= 2, "the stages install through scripts/setup")
check(any("--runtime-packages-only" in r for r in runs), "the runtime stage installs runtime packages only")
for l in lines:
    if l.startswith("COPY ") and "--from=" not in l:
        for src in l.split()[1:-1]:
            check((root / src).exists() or src == ".", f"COPY source {src} exists")
# The runtime image's own instructions: its stage and the stages it is built FROM, in order.
stage_lines, parent, current = {}, {}, None
for l in lines:
    if l.startswith("FROM "):
        words = l.split()
        current = words[3] if len(words) == 4 else words[1]
        parent[current] = words[1]
        stage_lines[current] = []
    elif current:
        stage_lines[current].append(l)
chain, name = [], "runtime"
while name in stage_lines:
    chain.insert(0, name)
    name = parent[name]
runtime_lines = [l for n in chain for l in stage_lines[n]]
def last(instruction):
    found = [l for l in runtime_lines if l.startswith(instruction + " ")]
    return found[-1] if found else ""
check(chain and chain[-1] == "runtime", f"a runtime stage ({' <- '.join(reversed(chain))})")
check(last("USER").split()[1:2] not in ([], ["root"], ["0"]), f"the runtime image runs as a non-root user ({last('USER')})")
check("/data" in last("VOLUME"), "the runtime image's data folder is a volume")
check("/readyz" in last("HEALTHCHECK"), "the runtime image has a readiness HEALTHCHECK (/readyz)")
check("mimicd" in last("CMD"), "the runtime image starts mimicd")
check("MIMIC_NATIVE=OFF" in dockerfile, "the image's binaries are portable (no -march=native)")

setup = (root / "scripts" / "setup").read_text()
check("--runtime-packages-only" in setup, "scripts/setup knows --runtime-packages-only")
m = re.search(r"^runtime_packages=\((.*?)^\)", setup, re.M | re.S)
runtime = set(re.sub(r"#[^\n]*", "", m.group(1)).split()) if m else set()
tools = {"g++", "gcc", "clang", "cmake", "ninja-build", "pkg-config", "npm", "nodejs"}
check(bool(runtime) and not any(p.endswith("-dev") or p in tools for p in runtime),
      f"the runtime packages hold no headers or compilers ({sorted(p for p in runtime if p.endswith('-dev') or p in tools)})")
# Every library the built binaries link comes from a runtime package (libc6 is in every image).
sanitizer = re.compile(r"^lib(a|ub|l|t)san")
for binary in sys.argv[2:]:
    needed = re.findall(r"\(NEEDED\).*\[(.+)\]", subprocess.run(["readelf", "-d", binary], capture_output=True, text=True).stdout)
    check(bool(needed), f"{binary} has dynamic libraries to check (readelf -d)")
    resolved = dict(re.findall(r"^\s*(\S+) => (\S+)", subprocess.run(["ldd", binary], capture_output=True, text=True).stdout, re.M))
    for lib in needed:
        if sanitizer.match(lib):
            continue
        owner = ""
        path = pathlib.Path(resolved.get(lib, lib))
        for candidate in (path, pathlib.Path("/usr") / path.relative_to("/") if path.is_absolute() and not str(path).startswith("/usr/") else path):
            r = subprocess.run(["dpkg", "-S", str(candidate)], capture_output=True, text=True)
            if r.returncode == 0:
                owner = r.stdout.split(":")[0]
                break
        check(owner == "libc6" or owner in runtime,
              f"{pathlib.Path(binary).name} links {lib}: its package {owner or '(none found)'} is a runtime package")

compose_text = (root / "docker" / "compose.yaml").read_text()
compose = yaml.safe_load(compose_text)
services = compose.get("services", {})
check({"server", "e2e"} <= set(services), f"services server and e2e ({sorted(services)})")
server, e2e = services.get("server", {}), services.get("e2e", {})
check(server.get("build", {}).get("dockerfile") == "docker/Dockerfile", "server builds docker/Dockerfile")
check(any(str(p).endswith(":8080") for p in server.get("ports", [])), f"server publishes its port ({server.get('ports')})")
check("/readyz" in " ".join(server.get("healthcheck", {}).get("test", [])), "server's health check is readiness (/readyz)")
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

# The scale-out profile: PostgreSQL, two replicas on it sharing one recordings volume, nginx in
# front of both, and the same e2e through nginx; the database and balancer stages install through
# scripts/setup, and the balancer's configuration template is what its entrypoint fills in.
for stage, flag in (("database", "--database-packages-only"), ("balancer", "--balancer-packages-only")):
    check(any(flag in l for l in stage_lines.get(stage, [])), f"the {stage} stage installs with scripts/setup {flag}")
    check(flag in setup, f"scripts/setup knows {flag}")
    check(any(l.startswith("HEALTHCHECK") for l in stage_lines.get(stage, [])), f"the {stage} stage has a HEALTHCHECK")
    check(any(l.startswith("USER ") and l.split()[1] not in ("root", "0") for l in stage_lines.get(stage, [])),
          f"the {stage} stage runs as a non-root user")
scale_out = {name for name, svc in services.items() if "scale-out" in svc.get("profiles", [])}
check({"db", "server-1", "server-2", "balancer", "e2e-scale-out"} <= scale_out,
      f"the scale-out profile has db, two replicas, a balancer and its e2e ({sorted(scale_out)})")
replicas = [services.get(n, {}) for n in ("server-1", "server-2")]
urls = {r.get("environment", {}).get("MIMIC_DATABASE", "") for r in replicas}
check(len(urls) == 1 and next(iter(urls)).startswith("postgresql://") and "@db:" in next(iter(urls)),
      f"both replicas use the db service ({sorted(urls)})")
shared = [set(r.get("volumes", [])) for r in replicas]
check(all(r.get("environment", {}).get("MIMIC_RECORDINGS_DIR") for r in replicas) and shared[0] == shared[1] and
      any(v.endswith(":" + replicas[0]["environment"]["MIMIC_RECORDINGS_DIR"]) for v in shared[0]),
      "both replicas mount one recordings volume at MIMIC_RECORDINGS_DIR")
upstreams = services.get("balancer", {}).get("environment", {}).get("MIMIC_UPSTREAMS", "").split()
check(sorted(upstreams) == ["server-1:8080", "server-2:8080"], f"the balancer fronts both replicas ({upstreams})")
command2 = services.get("e2e-scale-out", {}).get("command", [])
check("--server" in command2 and command2[command2.index("--server") + 1] == "http://balancer:8080",
      "e2e-scale-out runs through the balancer")
template = (root / "docker" / "nginx.conf.in").read_text()
entry = (root / "docker" / "balancer.sh").read_text()
check(all(k in template and k in entry for k in ("@PORT@", "@SERVERS@")), "balancer.sh fills in every placeholder of nginx.conf.in")
check("proxy_request_buffering off" in template and "client_max_body_size 0" in template,
      "nginx streams uploads through and leaves their limits to mimicd")
container_e2e = (root / "scripts" / "container-e2e").read_text()
check("--target" in container_e2e and "build database" in container_e2e and "build balancer" in container_e2e,
      "scripts/container-e2e builds and runs the scale-out profile")

cli = shutil.which("docker-compose")
if cli:
    r = subprocess.run([cli, "-f", str(root / "docker" / "compose.yaml"), "config", "-q"], capture_output=True, text=True)
    check(r.returncode == 0, f"docker-compose config accepts the file ({r.stderr.strip()[:200]})")
else:
    print("note docker-compose is not installed here: the file was checked structurally only")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
