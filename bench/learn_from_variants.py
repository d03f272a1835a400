#!/usr/bin/python3
"""Learns LIB/SKILL on a running mimicd from five variations of an example demonstration (slower or
faster, the start moved, a sideways bump at mid-path: by construction, as
tests/api/test_versions_from_demos.py makes them), so that the version has a distribution to serve
spread= and via= from (docs/promp.md). Bounded: every wait gives up after 60 s.
Usage: learn_from_variants.py URL EXAMPLE_CSV LIB/SKILL"""
import json, math, sys, time, urllib.request

url, example, ref = sys.argv[1], sys.argv[2], sys.argv[3]
lib, skill = ref.split("/")
rows = [[float(v) for v in line.split(",")] for line in open(example).read().splitlines() if line and line[0].isdigit()]
duration = rows[-1][0]


def variant(speed, start_dx, bump):
    out = ["t,x,y,z,qw,qx,qy,qz,grip"]
    for r in rows:
        u = r[0] / duration
        w = 0.5 * (1 + math.cos(2 * math.pi * (u - 0.5) / 0.5)) if 0.25 <= u <= 0.75 else 0.0
        out.append(",".join(f"{v:.6f}" for v in [r[0] / speed, r[1] + start_dx * (1 - u), r[2] + bump * w, *r[3:8], r[8]]))
    return ("\n".join(out) + "\n").encode()


def call(method, path, body=None, content_type="application/json"):
    data = body if isinstance(body, bytes) or body is None else json.dumps(body).encode()
    req = urllib.request.Request(url + path, data=data, method=method, headers={"Content-Type": content_type})
    with urllib.request.urlopen(req, timeout=30) as r:
        return json.loads(r.read() or b"{}")


def done(job):
    for _ in range(600):
        j = call("GET", f"/v1/jobs/{job}")
        if j["state"] in ("done", "failed", "cancelled"):
            if j["state"] != "done":
                sys.exit(f"job {job} {j['state']}: {j.get('error')}")
            return j
        time.sleep(0.1)
    sys.exit(f"job {job} did not end within 60 s")


demos = []
for i, (speed, dx, bump) in enumerate([(1.0, 0, 0), (0.9, 0.01, 0.01), (1.1, -0.01, -0.01), (0.95, 0.005, 0.02), (1.05, -0.005, -0.02)]):
    up = call("POST", f"/v1/demos?name=variant-{i}", variant(speed, dx, bump), "text/csv")
    done(up["job"]["id"])
    demos.append(up["demo"]["id"])
learned = call("POST", f"/v1/libraries/{lib}/skills/{skill}/versions", {"demos": demos})
print(f"{ref} v{done(learned['job']['id'])['result_version']} from {len(demos)} demos")
