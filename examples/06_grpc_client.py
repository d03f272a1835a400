#!/usr/bin/python3
"""06: the gRPC face from Python, as from a notebook. Uploads a demonstration, follows its jobs
with WatchJob, then asks the learned skill for a trajectory to a new start and goal and streams
it paced at its dt, as a controller would receive it.

The client code is generated from schema/proto with Debian's tools (no pip):
    protoc --proto_path=schema/proto --python_out=gen --grpc_out=gen \\
      --plugin=protoc-gen-grpc=/usr/bin/grpc_python_plugin schema/proto/mimic/v1/skill_library.proto
    PYTHONPATH=gen examples/06_grpc_client.py 127.0.0.1:9090 --csv examples/pick-and-place.csv
"""
import argparse
import time

import grpc
from mimic.v1 import skill_library_pb2 as pb
from mimic.v1 import skill_library_pb2_grpc as rpc

parser = argparse.ArgumentParser()
parser.add_argument("server", help="host:port of mimicd --grpc-port")
parser.add_argument("--token", default="")
parser.add_argument("--csv", required=True, help="a demonstration (t,x,y,z,qw,qx,qy,qz,grip)")
args = parser.parse_args()

stub = rpc.SkillLibraryStub(grpc.insecure_channel(args.server))
auth = [("authorization", f"Bearer {args.token}")] if args.token else []

# The library, then the recording in 64 KiB chunks: its header first says what it is.
try:
    stub.CreateLibrary(pb.CreateLibraryRequest(name="notebook"), metadata=auth)
except grpc.RpcError as e:
    if e.code() != grpc.StatusCode.FAILED_PRECONDITION:  # it exists already
        raise
data = open(args.csv, "rb").read()
chunks = [pb.UploadDemoRequest(header=pb.UploadHeader(format="csv", learn="notebook/reach", size=len(data)))]
chunks += [pb.UploadDemoRequest(chunk=data[i:i + 65536]) for i in range(0, len(data), 65536)]
upload = stub.UploadDemo(iter(chunks), metadata=auth)

# Extraction, then learning: each job watched until it ends.
job = upload.job
while True:
    for job in stub.WatchJob(pb.JobRef(id=job.id), metadata=auth):
        print(f"job {job.id} {job.kind}: {job.state}")
    if job.state != "done" or not job.next_job:
        break
    job = pb.Job(id=job.next_job)
if job.state != "done":
    raise SystemExit(f"job {job.id} failed: {job.error.code}: {job.error.message}")

# A new start and goal; the setpoints paced at the trajectory's dt, as a controller takes them.
request = pb.TrajectoryRequest(lib="notebook", skill="reach", start=pb.Vec3(x=0.37, y=-0.34, z=0.22),
                               goal=pb.Vec3(x=0.51, y=0.11, z=0.31), dt=0.01)
begun, late = time.monotonic(), []
for sp in stub.StreamTrajectory(pb.StreamTrajectoryRequest(trajectory=request, paced=True), metadata=auth):
    late.append(time.monotonic() - begun - sp.t)
    if sp.index % 100 == 0 or sp.last:
        print(f"t={sp.t:5.2f} s  x={sp.position.x:.3f} y={sp.position.y:.3f} z={sp.position.z:.3f}  gripper={sp.gripper:.0f}")
print(f"{len(late)} setpoints from version {sp.version}, received at most {max(late) * 1e3:.1f} ms after their time")
