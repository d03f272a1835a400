#!/usr/bin/python3
"""The gRPC face against a live mimicd, from Python (Debian's python3-grpcio, the code generated
here from schema/proto by protoc and grpc_python_plugin): every RPC of mimic.v1.SkillLibrary, each
bad input with its status and the field named in the status details, auth and scopes, the health
service and reflection, the REST and gRPC faces giving the same doubles for the same query, and a
kill -9 during a streamed upload storing nothing. Then the Python example of examples/ runs.
`mimic execute --server grpc://...` gives the report it gives over HTTP, and the C++ client of
cpp_contract.cpp calls every RPC too.
Usage: test_grpc.py MIMICD MIMIC PROTO_DIR EXAMPLE_CSV EXAMPLE_PY CPP_CONTRACT"""
import json
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "api"))
from mimicd_harness import Server  # noqa: E402

MIMICD, MIMIC, PROTO_DIR, CSV, EXAMPLE, CPP_CONTRACT = sys.argv[1:7]
GEN = tempfile.mkdtemp(prefix="mimic-grpc-gen-")
subprocess.run(["protoc", f"--proto_path={PROTO_DIR}", f"--python_out={GEN}", f"--grpc_out={GEN}",
                "--plugin=protoc-gen-grpc=/usr/bin/grpc_python_plugin",
                os.path.join(PROTO_DIR, "mimic", "v1", "skill_library.proto")], check=True)
sys.path.insert(0, GEN)
import grpc  # noqa: E402
from mimic.v1 import skill_library_pb2 as pb  # noqa: E402
from mimic.v1 import skill_library_pb2_grpc as rpc  # noqa: E402

ADMIN = "grpc-admin-token"
START, GOAL = (0.37, -0.34, 0.22), (0.51, 0.11, 0.31)


def vec(p):
    return pb.Vec3(x=p[0], y=p[1], z=p[2])


def struct(**fields):
    from google.protobuf import struct_pb2
    s = struct_pb2.Struct()
    s.update(fields)
    return s


def grpc_server(*args):
    work = tempfile.mkdtemp(prefix="mimicd-grpc-")
    port_file = os.path.join(work, "grpc-port")
    s = Server(MIMICD, data_dir=os.path.join(work, "data"),
               args=["--grpc-port", "0", "--grpc-port-file", port_file, *args]).start()
    for _ in range(200):  # written before the HTTP port file; bounded anyway
        if os.path.exists(port_file):
            break
        time.sleep(0.02)
    s.grpc_port = int(open(port_file).read())
    s.work = work
    return s


def problem(err):
    """The mimic.v1.Problem in a failed call's status details."""
    details = dict(err.trailing_metadata() or ()).get("grpc-status-details-bin")
    assert details, f"no status details: {err.code()} {err.details()}"
    status = pb.RpcStatus.FromString(details)
    p = pb.Problem()
    assert status.details[0].Unpack(p)
    assert status.code == err.code().value[0]
    return p


class Recorder:
    """The stub, recording which RPCs were called (every one must be)."""

    def __init__(self, channel, token):
        self.stub, self.called, self.token = rpc.SkillLibraryStub(channel), set(), token

    def __getattr__(self, name):
        method = getattr(self.stub, name)

        def call(request, token=None, **kw):
            self.called.add(name)
            t = self.token if token is None else token
            return method(request, metadata=[("authorization", f"Bearer {t}")] if t else [], timeout=120, **kw)
        return call


class Grpc(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.server = grpc_server("--token", ADMIN)
        cls.channel = grpc.insecure_channel(f"127.0.0.1:{cls.server.grpc_port}")
        cls.api = Recorder(cls.channel, ADMIN)

    @classmethod
    def tearDownClass(cls):
        cls.channel.close()
        assert cls.server.stop() == 0, cls.server.output()
        shutil.rmtree(cls.server.work, ignore_errors=True)

    def refused(self, code, field, fn, *args, **kw):
        with self.assertRaises(grpc.RpcError) as caught:
            r = fn(*args, **kw)
            if hasattr(r, "__iter__") and not isinstance(r, (bytes, str)):
                list(r)
        err = caught.exception
        self.assertEqual(err.code(), code, err.details())
        p = problem(err)
        self.assertEqual(p.field, field, p)
        self.assertTrue(p.message and p.code, p)
        return p

    def upload(self, data, **header):
        def parts():
            yield pb.UploadDemoRequest(header=pb.UploadHeader(**header))
            for i in range(0, len(data), 4096):
                yield pb.UploadDemoRequest(chunk=data[i:i + 4096])
        return self.api.UploadDemo(parts())

    def watch(self, job_id):
        states = list(self.api.WatchJob(pb.JobRef(id=job_id)))
        self.assertIn(states[-1].state, ("done", "failed"))
        self.assertEqual(len({(s.state, s.updated_at, s.progress.frames_done) for s in states}), len(states), "only changes are sent")
        return states

    def test_every_rpc_its_errors_and_the_same_numbers_as_rest(self):
        api, I = self.api, grpc.StatusCode.INVALID_ARGUMENT
        with open(CSV, "rb") as f:
            csv = f.read()
        # Libraries.
        self.assertEqual(api.CreateLibrary(pb.CreateLibraryRequest(name="arm", description="a lab")).name, "arm")
        self.refused(grpc.StatusCode.FAILED_PRECONDITION, "", api.CreateLibrary, pb.CreateLibraryRequest(name="arm"))
        self.refused(I, "name", api.CreateLibrary, pb.CreateLibraryRequest(name="no spaces"))
        self.assertIn("arm", [l.name for l in api.ListLibraries(pb.ListLibrariesRequest(prefix="a")).libraries])
        self.assertEqual(api.GetLibrary(pb.LibraryRef(lib="arm")).description, "a lab")
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetLibrary, pb.LibraryRef(lib="none"))
        self.refused(I, "lib", api.GetLibrary, pb.LibraryRef())
        # A demo streamed in, extracted and learned, each job watched to its end.
        up = self.upload(csv, format="csv", name="example", learn="arm/reach", size=len(csv))
        self.assertEqual((up.demo.name, up.job.kind, up.reused), ("example", "extract", False))
        extract = self.watch(up.job.id)
        self.assertEqual(extract[-1].state, "done")
        self.assertEqual(extract[-1].progress.frames_total, extract[-1].progress.frames_done)
        learn = self.watch(extract[-1].next_job)[-1]
        self.assertEqual((learn.state, learn.result_version, learn.learn.library, learn.learn.skill), ("done", 1, "arm", "reach"))
        again = self.upload(csv, format="csv", name="example", learn="arm/reach", size=len(csv))
        self.assertTrue(again.reused)  # the HTTP default: the same upload is the same demo
        # Uploads refused as the HTTP API refuses them, by field.
        self.refused(I, "header", api.UploadDemo, iter([pb.UploadDemoRequest(chunk=b"t,x\n")]))
        self.refused(I, "format", lambda: self.upload(csv, name="no-format"))
        self.refused(I, "size", lambda: self.upload(csv, format="csv", size=len(csv) + 10))
        self.refused(I, "learn", lambda: self.upload(csv, format="csv", learn="no-slash"))
        self.refused(I, "bases", lambda: self.upload(csv, format="csv", learn="arm/reach", params={"bases": "many"}))
        self.refused(grpc.StatusCode.RESOURCE_EXHAUSTED, "body", lambda: self.upload(csv, format="csv", size=1 << 40))
        self.refused(I, "body", lambda: self.upload(b"PK\x03\x04 not really", format="csv"))
        # Demos and jobs.
        demo = up.demo.id
        self.assertIn(demo, [d.id for d in api.ListDemos(pb.ListDemosRequest(limit=10)).demos])
        got = api.GetDemo(pb.DemoRef(id=demo))
        self.assertEqual((got.status, got.format, got.content_kind), ("done", "csv", "demonstration"))
        self.assertEqual(got.report.fields["frames_total"].number_value, 121)
        self.assertEqual(json.loads(api.GetDemoTrack(pb.DemoRef(id=demo)).json)["kind"], "demonstration")
        self.refused(I, "id", api.GetDemo, pb.DemoRef(id=0))  # proto3: 0 is no id at all
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetDemo, pb.DemoRef(id=12345))
        self.assertEqual(len(api.ListJobs(pb.ListJobsRequest(demo=demo)).jobs), 2)
        self.refused(I, "state", api.ListJobs, pb.ListJobsRequest(state="sleeping"))
        self.assertEqual(api.GetJob(pb.JobRef(id=up.job.id)).state, "done")
        self.refused(grpc.StatusCode.FAILED_PRECONDITION, "", api.CancelJob, pb.JobRef(id=up.job.id))
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.WatchJob, pb.JobRef(id=9999))
        spare = self.upload(csv + b"\n", format="csv", name="spare")
        self.watch(spare.job.id)
        api.DeleteDemo(pb.DemoRef(id=spare.demo.id))
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetDemo, pb.DemoRef(id=spare.demo.id))
        # Skills, versions, aliases.
        self.assertEqual([s.name for s in api.ListSkills(pb.ListSkillsRequest(lib="arm")).skills], ["reach"])
        skill = api.UpdateSkill(pb.UpdateSkillRequest(lib="arm", skill="reach", description="reach over", tags={"robot": "panda"}))
        self.assertEqual((skill.description, dict(skill.tags)), ("reach over", {"robot": "panda"}))
        self.assertEqual(api.GetSkill(pb.SkillRef(lib="arm", skill="reach")).latest_version, 1)
        self.refused(I, "default_alias", api.UpdateSkill, pb.UpdateSkillRequest(lib="arm", skill="reach", default_alias="missing"))
        learned = api.LearnVersion(pb.LearnVersionRequest(lib="arm", skill="reach", demo=demo, params=struct(bases=20)))
        self.assertEqual(self.watch(learned.job.id)[-1].result_version, 2)
        same = api.LearnVersion(pb.LearnVersionRequest(lib="arm", skill="reach", demo=demo, params=struct(bases=20)))
        self.assertEqual(same.version.number, 2)  # learned already: the version, no job
        self.refused(grpc.StatusCode.INVALID_ARGUMENT, "params.bases", api.LearnVersion,
                     pb.LearnVersionRequest(lib="arm", skill="reach", demo=demo, params=struct(bases=-3)))
        self.assertEqual([v.number for v in api.ListVersions(pb.ListVersionsRequest(lib="arm", skill="reach")).versions], [1, 2])
        v2 = api.GetVersion(pb.VersionRef(lib="arm", skill="reach", n=2, include_skill=True))
        self.assertEqual((v2.params.fields["bases"].number_value, v2.demo), (20, demo))
        self.assertGreater(v2.skill_document.fields["tau"].number_value, 0)
        self.assertEqual(api.UpdateVersion(pb.UpdateVersionRequest(lib="arm", skill="reach", n=2, description="finer")).description, "finer")
        self.assertEqual(api.SetAlias(pb.SetAliasRequest(lib="arm", skill="reach", alias="stable", version=1)).version, 1)
        self.assertEqual(api.GetAlias(pb.AliasRef(lib="arm", skill="reach", alias="stable")).version, 1)
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.SetAlias, pb.SetAliasRequest(lib="arm", skill="reach", alias="x", version=9))
        self.refused(I, "alias", api.GetAlias, pb.AliasRef(lib="arm", skill="reach", alias=".hidden"))
        # Trajectories: the same doubles as the HTTP face's precision=full JSON, bit for bit.
        request = pb.TrajectoryRequest(lib="arm", skill="reach", version=2, start=vec(START), goal=vec(GOAL), dt=0.005)
        t = api.GetTrajectory(request)
        rest = self.server.request("GET", "/v1/libraries/arm/skills/reach/trajectory?version=2&precision=full&dt=0.005&start="
                                   + ",".join(map(repr, START)) + "&goal=" + ",".join(map(repr, GOAL))).json()
        self.assertEqual(list(t.t), rest["t"])
        rows = lambda column, k: [list(column[i:i + k]) for i in range(0, len(column), k)]  # noqa: E731
        self.assertEqual(rows(t.position, 3), rest["position"])
        self.assertEqual(rows(t.orientation, 4), rest["orientation"])
        self.assertEqual(rows(t.velocity, 3), rest["velocity"])
        self.assertEqual(rows(t.acceleration, 3), rest["acceleration"])
        self.assertEqual(rows(t.angular_velocity, 3), rest["angular_velocity"])
        self.assertEqual(list(t.gripper), rest["gripper"])
        self.assertEqual((t.version, t.reached_goal, t.goal_distance), (2, rest["reached_goal"], rest["goal_distance"]))
        self.assertEqual(api.GetTrajectory(pb.TrajectoryRequest(lib="arm", skill="reach", alias="stable", start=vec(START), goal=vec(GOAL))).version, 1)
        self.refused(I, "goal", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START)))
        self.refused(I, "start", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", start=vec((1e6, 0, 0)), goal=vec(GOAL)))
        self.refused(I, "dt", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), dt=1e-4, duration=3000))
        self.refused(I, "alias", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", version=1, alias="stable", start=vec(START), goal=vec(GOAL)))
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="none", start=vec(START), goal=vec(GOAL)))
        # Streamed: the same samples, in order; paced, on the trajectory's own clock.
        fast = list(api.StreamTrajectory(pb.StreamTrajectoryRequest(trajectory=request)))
        self.assertEqual([s.t for s in fast], list(t.t))
        self.assertEqual([[s.position.x, s.position.y, s.position.z] for s in fast], rest["position"])
        self.assertEqual(([s.index for s in fast], fast[-1].last, fast[0].last), (list(range(len(fast))), True, False))
        short = pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), duration=0.5, dt=0.01, continue_past_tau=False)
        paced = list(api.StreamTrajectory(pb.StreamTrajectoryRequest(trajectory=short, paced=True)))
        sent = (paced[-1].sent_unix_ns - paced[0].sent_unix_ns) / 1e9
        self.assertAlmostEqual(sent, paced[-1].t - paced[0].t, delta=0.05, msg="paced at the trajectory's dt")
        self.refused(I, "goal", api.StreamTrajectory, pb.StreamTrajectoryRequest(trajectory=pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START))))
        # Within the Panda's limits as the HTTP face serves it: the time scale, the limit that set
        # it and the reply's limits members; too fast is slowed (the stream's first setpoint says
        # how much), time_scaling=off refused naming the limit, limits=none the raw DMP.
        self.assertEqual((t.time_scale, t.binding_limit, t.within_limits), (1.0, "", True))
        self.assertEqual(json.loads(t.limits_json)["feasibility"], rest["feasibility"])
        quick = pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), duration=0.6)
        q = api.GetTrajectory(quick)
        self.assertTrue(q.time_scale > 1 and q.binding_limit and q.within_limits, (q.time_scale, q.binding_limit))
        first = next(iter(api.StreamTrajectory(pb.StreamTrajectoryRequest(trajectory=quick))))
        self.assertEqual((first.time_scale, first.binding_limit), (q.time_scale, q.binding_limit))
        self.refused(I, "duration", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL),
                                                                            duration=0.6, time_scaling="off"))
        raw = api.GetTrajectory(pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), duration=0.6, limits="none"))
        self.assertEqual((raw.within_limits, json.loads(raw.limits_json)["limits"]), (False, "none"))
        self.assertLess(raw.t[-1], q.t[-1])
        # Obstacles as the HTTP query's (docs/obstacles.md): far off, the same path and its
        # clearance reported; at the goal refused naming it; a bad one named.
        far = json.dumps([{"shape": "sphere", "position": [-0.5, 0, 0.3], "radius": 0.05}])
        plain = api.GetTrajectory(pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL)))
        clear = api.GetTrajectory(pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), obstacles=far))
        self.assertEqual(list(clear.position), list(plain.position))
        self.assertTrue(json.loads(clear.limits_json)["obstacles"]["clear"])
        at_goal = json.dumps([{"shape": "sphere", "position": list(GOAL), "radius": 0.03}])
        self.refused(I, "obstacles[0]", api.GetTrajectory, pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), obstacles=at_goal))
        self.refused(I, "obstacles[0].radius", api.GetTrajectory,
                     pb.TrajectoryRequest(lib="arm", skill="reach", start=vec(START), goal=vec(GOAL), obstacles='[{"shape":"sphere","position":[0,0,0]}]'))
        # Export, import elsewhere, then the deletes.
        doc = json.loads(api.ExportLibrary(pb.LibraryRef(lib="arm")).json)
        self.assertEqual(doc["kind"], "library_export")
        text = api.ExportLibrary(pb.LibraryRef(lib="arm")).json.replace('"name":"arm"', '"name":"arm-copy"', 1)
        self.assertEqual(api.ImportLibrary(pb.Document(json=text)).name, "arm-copy")
        self.refused(I, "json", api.ImportLibrary, pb.Document(json="{not json"))
        api.DeleteAlias(pb.AliasRef(lib="arm", skill="reach", alias="stable"))
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetAlias, pb.AliasRef(lib="arm", skill="reach", alias="stable"))
        api.DeleteSkill(pb.SkillRef(lib="arm-copy", skill="reach"))
        api.DeleteLibrary(pb.LibraryRef(lib="arm-copy"))
        self.refused(grpc.StatusCode.NOT_FOUND, "", api.GetLibrary, pb.LibraryRef(lib="arm-copy"))
        # Every RPC of the service was called.
        methods = set(pb.DESCRIPTOR.services_by_name["SkillLibrary"].methods_by_name)
        self.assertEqual(methods - api.called, set(), "RPCs this test never called")

    def test_spread_and_via_points_as_rest_serves_them(self):
        """A version learned from several demos (docs/promp.md): LearnVersion with demos is a job as
        for one; spread and via give the doubles the HTTP face gives; a via on a one-demo version is
        INVALID_ARGUMENT naming via, as HTTP's 422."""
        api, I = self.api, grpc.StatusCode.INVALID_ARGUMENT
        rows = [line.split(",") for line in open(CSV).read().splitlines() if line[:1].isdigit()]
        ids = []
        for k, (speed, bump) in enumerate([(1.0, 0.0), (0.9, 0.02), (1.1, -0.015)]):
            # The example slower or faster, bent sideways at mid-path: known variation.
            lines = ["t,x,y,z,qw,qx,qy,qz,grip"]
            for r in rows:
                u = float(r[0]) / float(rows[-1][0])
                lines.append(",".join([f"{float(r[0]) / speed:.6f}", r[1], f"{float(r[2]) + bump * math.sin(math.pi * u):.6f}", *r[3:]]))
            data = ("\n".join(lines) + "\n").encode()
            up = self.upload(data, format="csv", name=f"several-{k}", size=len(data))
            self.assertEqual(self.watch(up.job.id)[-1].state, "done")
            ids.append(up.demo.id)
        api.CreateLibrary(pb.CreateLibraryRequest(name="many"))
        one = api.LearnVersion(pb.LearnVersionRequest(lib="many", skill="pick", demo=ids[0]))
        self.assertEqual(self.watch(one.job.id)[-1].result_version, 1)
        learned = api.LearnVersion(pb.LearnVersionRequest(lib="many", skill="pick", demos=ids))
        self.assertEqual((learned.job.kind, list(learned.job.demos), learned.job.exclude_outliers), ("learn", ids, False))
        self.assertEqual(self.watch(learned.job.id)[-1].result_version, 2)
        again = api.LearnVersion(pb.LearnVersionRequest(lib="many", skill="pick", demos=ids)).version
        self.assertEqual((again.number, list(again.demos)), (2, ids))
        self.refused(I, "demos", api.LearnVersion, pb.LearnVersionRequest(lib="many", skill="pick", demos=[ids[0]]))
        self.refused(grpc.StatusCode.NOT_FOUND, "demos", api.LearnVersion, pb.LearnVersionRequest(lib="many", skill="pick", demos=[ids[0], 999999]))

        rest_query = "/v1/libraries/many/skills/pick/trajectory?version=2&precision=full&dt=0.01&start=" + \
            ",".join(map(repr, START)) + "&goal=" + ",".join(map(repr, GOAL))
        request = pb.TrajectoryRequest(lib="many", skill="pick", version=2, start=vec(START), goal=vec(GOAL), dt=0.01, spread=True)
        t = api.GetTrajectory(request)
        rest = self.server.request("GET", rest_query + "&spread=1").json()
        triples = lambda column: [list(column[i:i + 3]) for i in range(0, len(column), 3)]  # noqa: E731
        self.assertEqual(list(t.t), rest["t"])
        self.assertEqual(triples(t.position_std), rest["position_std"])
        self.assertEqual(triples(t.orientation_std), rest["orientation_std"])
        self.assertGreater(max(math.hypot(*s) for s in rest["position_std"]), 0.003)
        stream = list(api.StreamTrajectory(pb.StreamTrajectoryRequest(trajectory=request)))
        self.assertEqual([[s.position_std.x, s.position_std.y, s.position_std.z] for s in stream], rest["position_std"])
        plain = api.GetTrajectory(pb.TrajectoryRequest(lib="many", skill="pick", version=2, start=vec(START), goal=vec(GOAL), dt=0.01))
        self.assertEqual((list(plain.position), list(plain.position_std)), (list(t.position), []))
        # Via-points: the conditioned trajectory and its band, the same doubles as HTTP's.
        k = len(rest["t"]) // 2
        p = rest["position"][k]
        points = [pb.ViaPoint(t=rest["t"][k], position=vec((p[0], p[1] + 0.01, p[2]))),
                  pb.ViaPoint(t=rest["t"][k // 2], position=vec(rest["position"][k // 2]), sigma=0.002)]
        via_text = ";".join([f"{rest['t'][k]!r},{p[0]!r},{p[1] + 0.01!r},{p[2]!r}",
                             ",".join(map(repr, [rest["t"][k // 2], *rest["position"][k // 2], 0.002]))])
        request.via.extend(points)
        request.limits = "none"  # the points as given, whatever the arm would make of them
        v = api.GetTrajectory(request)
        rest_via = self.server.request("GET", rest_query + "&limits=none&spread=1&via=" + via_text).json()
        self.assertEqual(triples(v.position), rest_via["position"])
        self.assertEqual(triples(v.position_std), rest_via["position_std"])
        self.assertNotEqual(list(v.position), list(t.position))
        # A version learned from one demo has no distribution: as HTTP's 422, naming the field.
        for field, extra in (("via", {"via": points[:1]}), ("spread", {"spread": True})):
            self.refused(I, field, api.GetTrajectory, pb.TrajectoryRequest(lib="many", skill="pick", version=1, start=vec(START), goal=vec(GOAL), **extra))
            self.refused(I, field, api.StreamTrajectory, pb.StreamTrajectoryRequest(
                trajectory=pb.TrajectoryRequest(lib="many", skill="pick", version=1, start=vec(START), goal=vec(GOAL), **extra)))
        http_one = self.server.request("GET", "/v1/libraries/many/skills/pick/trajectory?version=1&start=" + ",".join(map(repr, START)) +
                                       "&goal=" + ",".join(map(repr, GOAL)) + "&via=" + via_text.split(";")[0])
        self.assertEqual((http_one.status, http_one.json()["field"]), (422, "via"))
        self.refused(I, "via", api.GetTrajectory, pb.TrajectoryRequest(lib="many", skill="pick", version=2, start=vec(START), goal=vec(GOAL),
                                                                       via=[pb.ViaPoint(t=999, position=vec(GOAL))]))
        # A point without its position is not the base's origin: refused naming via.
        missing = self.refused(I, "via", api.GetTrajectory, pb.TrajectoryRequest(lib="many", skill="pick", version=2, start=vec(START), goal=vec(GOAL),
                                                                                 via=[pb.ViaPoint(t=rest["t"][k])]))
        self.assertIn("position is missing", missing.message)

    def test_auth_takes_the_token_from_the_metadata_with_the_http_scopes(self):
        api = self.api
        self.refused(grpc.StatusCode.UNAUTHENTICATED, "Authorization", api.CreateLibrary, pb.CreateLibraryRequest(name="x"), token="")
        self.refused(grpc.StatusCode.UNAUTHENTICATED, "Authorization", api.CreateLibrary, pb.CreateLibraryRequest(name="x"), token="wrong")
        issued = self.server.request("POST", "/v1/tokens", {"name": "reader", "scope": "read"},
                                     headers={"Authorization": f"Bearer {ADMIN}"}).json()
        p = self.refused(grpc.StatusCode.PERMISSION_DENIED, "Authorization", api.CreateLibrary, pb.CreateLibraryRequest(name="x"), token=issued["token"])
        self.assertEqual(p.code, "insufficient_scope")
        self.assertEqual(p.http_status, 403)
        api.ListLibraries(pb.ListLibrariesRequest(), token=issued["token"])  # reads stay open
        api.ListLibraries(pb.ListLibrariesRequest(), token="")

    def test_health_and_reflection(self):
        # grpc.health.v1.Health/Check with the service's name: SERVING (HealthCheckResponse.status 1).
        check = self.channel.unary_unary("/grpc.health.v1.Health/Check")
        name = b"mimic.v1.SkillLibrary"
        self.assertEqual(check(b"", timeout=10), b"\x08\x01")
        self.assertEqual(check(b"\x0a" + bytes([len(name)]) + name, timeout=10), b"\x08\x01")
        # Server reflection lists the service (ServerReflectionRequest.list_services, field 7).
        reflect = self.channel.stream_stream("/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo")
        replies = list(reflect(iter([b"\x3a\x00"]), timeout=10))
        self.assertIn(name, replies[0])
        self.assertIn(b"grpc.health.v1.Health", replies[0])

    def test_cpp_client_calls_every_rpc(self):
        out = subprocess.run([CPP_CONTRACT, f"127.0.0.1:{self.server.grpc_port}", ADMIN, CSV], capture_output=True, text=True, timeout=300)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        self.assertIn("all checks passed", out.stdout)

    def test_python_example(self):
        out = subprocess.run([sys.executable, EXAMPLE, f"127.0.0.1:{self.server.grpc_port}", "--token", ADMIN, "--csv", CSV],
                             env=dict(os.environ, PYTHONPATH=GEN), capture_output=True, text=True, timeout=180)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("setpoints", out.stdout)


    def test_mimic_execute_streams_the_setpoints_over_grpc(self):
        with open(CSV, "rb") as f:
            data = f.read()
        self.api.CreateLibrary(pb.CreateLibraryRequest(name="panda"))
        up = self.upload(data, format="csv", learn="panda/reach", reuse=False)
        self.watch(self.watch(up.job.id)[-1].next_job)
        reports = {}
        for scheme, port in (("grpc", self.server.grpc_port), ("http", self.server.port)):
            out = os.path.join(self.server.work, f"{scheme}.json")
            r = subprocess.run([MIMIC, "execute", "panda/reach", "--start", "0.4,-0.3,0.2", "--goal", "0.5,0.2,0.3", "--dt", "0.002",
                                "--scene", "none", "--server", f"{scheme}://127.0.0.1:{port}", "--token", ADMIN, "--report", out],
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out) as f:
                reports[scheme] = {k: v for k, v in json.load(f).items() if "wall" not in k and "real_time" not in k}
        self.assertEqual(reports["grpc"], reports["http"])
        self.assertIn("position_rms_mm", reports["grpc"])
        # Refusals: one line naming the field, exit 4; no server, exit 5.
        bad = subprocess.run([MIMIC, "execute", "panda/none", "--start", "0.4,-0.3,0.2", "--goal", "0.5,0.2,0.3",
                              "--server", f"grpc://127.0.0.1:{self.server.grpc_port}"], capture_output=True, text=True, timeout=60)
        self.assertEqual(bad.returncode, 4, bad.stderr)
        self.assertEqual(len(bad.stderr.strip().splitlines()), 1, bad.stderr)
        gone = subprocess.run([MIMIC, "execute", "panda/reach", "--start", "0.4,-0.3,0.2", "--goal", "0.5,0.2,0.3",
                               "--server", "grpc://127.0.0.1:1"], capture_output=True, text=True, timeout=120)
        self.assertEqual(gone.returncode, 5, gone.stderr)


class KilledDuringUpload(unittest.TestCase):
    def test_kill9_during_a_streamed_upload_stores_nothing(self):
        s = grpc_server()
        try:
            channel = grpc.insecure_channel(f"127.0.0.1:{s.grpc_port}")
            stub = rpc.SkillLibraryStub(channel)
            sent_some, hold = threading.Event(), threading.Event()

            def parts():
                yield pb.UploadDemoRequest(header=pb.UploadHeader(format="archive", name="cut", size=64 << 20))
                for _ in range(8):
                    yield pb.UploadDemoRequest(chunk=b"\0" * (1 << 20))
                sent_some.set()
                hold.wait(30)  # the rest never comes: the server is killed meanwhile

            errors = []
            t = threading.Thread(target=lambda: errors.append(self._call(stub, parts)))
            t.start()
            self.assertTrue(sent_some.wait(30))
            uploads = os.path.join(s.data_dir, "uploads")
            deadline = time.monotonic() + 60  # until the server has written what came (bounded)
            while time.monotonic() < deadline:
                if any(os.path.getsize(os.path.join(uploads, f)) >= 8 << 20 for f in os.listdir(uploads)):
                    break
                time.sleep(0.02)
            self.assertTrue(os.listdir(uploads), "a partial upload on disk before the kill")
            os.kill(s.proc.pid, signal.SIGKILL)
            s.proc.wait(timeout=15)
            hold.set()
            t.join(30)
            self.assertEqual(errors and errors[0], grpc.StatusCode.UNAVAILABLE)
            s.start()
            self.assertEqual(s.request("GET", "/v1/demos").json()["demos"], [])
            self.assertEqual(os.listdir(uploads), [], "the partial upload is removed at start")
            self.assertEqual(os.listdir(os.path.join(s.data_dir, "recordings")), [])
            channel.close()
        finally:
            s.stop()
            shutil.rmtree(s.work, ignore_errors=True)

    @staticmethod
    def _call(stub, parts):
        try:
            stub.UploadDemo(parts(), timeout=60)
            return grpc.StatusCode.OK
        except grpc.RpcError as e:
            return e.code()


if __name__ == "__main__":
    try:
        unittest.main(argv=[sys.argv[0], "-v"])
    finally:
        shutil.rmtree(GEN, ignore_errors=True)
