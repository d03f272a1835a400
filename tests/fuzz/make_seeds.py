#!/usr/bin/python3
"""Writes the fuzzers' seed corpora (tests/fuzz/corpus/<harness>/): small inputs of every shape
each reader takes, made here from scratch. The corpora are committed; run this again after a
reader learns a new format.
usage: make_seeds.py DOCUMENTS [CORPUS_DIR]
DOCUMENTS: a folder of the JSON codecs' documents (build/<preset>/tests/emit_documents DIR)."""
import io
import json
import os
import shutil
import struct
import subprocess
import sys
import tarfile
import tempfile
import zipfile

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "recording"))
import archives  # noqa: E402

DOCUMENTS = sys.argv[1]
OUT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "corpus")
W, H = 16, 12


def put(harness, name, data):
    os.makedirs(os.path.join(OUT, harness), exist_ok=True)
    with open(os.path.join(OUT, harness, name), "wb") as f:
        f.write(data.encode() if isinstance(data, str) else data)


def png(img):
    return cv2.imencode(".png", img)[1].tobytes()


COLOR = np.full((H, W, 3), (40, 120, 200), np.uint8)
DEPTH = np.full((H, W), 800, np.uint16)
INTRINSIC = {"width": W, "height": H, "intrinsic_matrix": [15.0, 0, 0, 0, 15.0, 0, 8.0, 6.0, 1], "depth_scale": 1000.0, "fps": 30.0}
MIMIC = {"camera": {"model": "pinhole", "fx": 15, "fy": 15, "cx": 8, "cy": 6, "width": W, "height": H,
                    "distortion": [0, 0, 0, 0, 0]},
         "depth_scale": 1000, "fps": 30, "hand": "largest",
         "camera_to_base": {"translation": [0.5, 0, 0.8], "rotation": [0, 1, 0, 0]},
         "landmarks": [[[8 + (i % 5) * 0.5, 6 + (i // 5) * 0.5] for i in range(21)], None]}


def open3d_folder(root, with_mimic):
    for d in ("color", "depth"):
        os.makedirs(os.path.join(root, d))
    for k in range(2):
        open(os.path.join(root, "color", f"{k:06d}.png"), "wb").write(png(COLOR))
        open(os.path.join(root, "depth", f"{k:06d}.png"), "wb").write(png(DEPTH))
    json.dump(INTRINSIC, open(os.path.join(root, "intrinsic.json"), "w"))
    if with_mimic:
        json.dump(MIMIC, open(os.path.join(root, "mimic.json"), "w"))


def tum_folder(root):
    for d in ("rgb", "depth"):
        os.makedirs(os.path.join(root, d))
    rgb, depth = ["# color images"], ["# depth maps"]
    for k in range(2):
        t = 1305031102.175304 + k / 30
        open(os.path.join(root, "rgb", f"{t:.6f}.png"), "wb").write(png(COLOR))
        open(os.path.join(root, "depth", f"{t:.6f}.png"), "wb").write(png(DEPTH * 5))
        rgb.append(f"{t:.6f} rgb/{t:.6f}.png")
        depth.append(f"{t + 0.001:.6f} depth/{t:.6f}.png")
    open(os.path.join(root, "rgb.txt"), "w").write("\n".join(rgb) + "\n")
    open(os.path.join(root, "depth.txt"), "w").write("\n".join(depth) + "\n")


def archive_seeds(work):
    o3d, o3d_m, tum = (os.path.join(work, n) for n in ("open3d", "open3d_mimic", "tum"))
    open3d_folder(o3d, False), open3d_folder(o3d_m, True), tum_folder(tum)
    for name, path in [("open3d.zip", archives.make_zip(o3d, os.path.join(work, "a.zip"), "rec/")),
                       ("open3d_mimic.tar", archives.make_tar(o3d_m, os.path.join(work, "b.tar"))),
                       ("tum.tar.gz", archives.make_tar(tum, os.path.join(work, "c.tar.gz"), "w:gz")),
                       ("tum.tar.xz", archives.make_tar(tum, os.path.join(work, "d.tar.xz"), "w:xz")),
                       ("traversal.tar", archives.tar_with(os.path.join(work, "e.tar"), [("../x.png", b"x")])),
                       ("symlink.tar", archives.tar_with(os.path.join(work, "f.tar"), [("color", ("symlink", "/"))]))]:
        put("archive", name, open(path, "rb").read())


def layout_seeds():
    # layout_fuzzer input: a layout byte (even: Open3D, odd: TUM), then files separated by NUL.
    put("layout", "open3d", b"\0" + json.dumps(INTRINSIC).encode())
    put("layout", "open3d_mimic", b"\0" + json.dumps(INTRINSIC).encode() + b"\0" + json.dumps(MIMIC).encode())
    fov = {"camera": {"model": "fov", "mount_height": 0.8, "fov_x_deg": 69, "fov_y_deg": 42, "width": W, "height": H},
           "timestamps": [0.0, 0.04]}
    put("layout", "open3d_fov", b"\2\0" + json.dumps(fov).encode())
    put("layout", "tum", b"\1# rgb\n1.0 rgb/1.0.png\n\0# depth\n1.001 depth_tum/1.0.png\n")
    put("layout", "tum_mimic", b"\1" + b"1.0 rgb/1.0.png\n\0" + b"1.0 depth_tum/1.0.png\n\0" + json.dumps({"depth_scale": 5000, "hand": "left"}).encode())


def bag_seeds(work):
    raw = os.path.join(work, "raw")
    for d in ("color", "depth"):
        os.makedirs(os.path.join(raw, d))
    for k in range(2):
        open(os.path.join(raw, "color", f"{k:06d}.rgb"), "wb").write(COLOR.tobytes())
        open(os.path.join(raw, "depth", f"{k:06d}.u16"), "wb").write(DEPTH.astype("<u2").tobytes())
    json.dump({"fx": 15.0, "cx": 8.0, "cy": 6.0, "width": W, "height": H, "baseline": 0.015, "fps": 30.0},
              open(os.path.join(raw, "camera.json"), "w"))
    writer = os.path.join(HERE, "..", "recording", "write_bag.py")
    for name, extra in [("plain.bag", []), ("lz4.bag", ["--compression", "lz4"]), ("bz2.bag", ["--compression", "bz2"]),
                        ("bgr_old_units.bag", ["--encoding", "bgr8", "--old-units-topic"])]:
        out = os.path.join(work, name)
        subprocess.run(["/usr/bin/python3", writer, raw, out] + extra, check=True)
        put("bag", name, open(out, "rb").read())


def trajectory_seeds():
    # trajectory_fuzzer input: a selector byte (0 demo CSV, 1 trajectory CSV, 2 demo JSON,
    # 3 trajectory JSON, 4 hand track JSON, 5 skill JSON, 6 learning parameters), then the text.
    rows = [(k / 10, 0.4 + 0.01 * k, -0.2 + 0.02 * k, 0.2, 1, 0, 0, 0, int(3 <= k < 6)) for k in range(10)]
    csv = "t,x,y,z,qw,qx,qy,qz,grip\n" + "".join(",".join(f"{v:g}" for v in r) + "\n" for r in rows)
    put("trajectory", "demo.csv", b"\0" + csv.encode())
    put("trajectory", "demo_noheader.csv", b"\0# comment\n" + "".join(f"{r[0]:g},{r[1]:g},{r[2]:g},{r[3]:g}\n" for r in rows).encode())
    put("trajectory", "trajectory.csv", b"\1" + csv.encode())
    # emit_documents' output, cut short: the JSON codecs' own documents.
    docs = {n: json.load(open(os.path.join(DOCUMENTS, n + ".json")))
            for n in ("demonstration", "trajectory", "hand_track", "skill-dmp", "skill-replay", "params")}
    for name in ("demonstration", "trajectory"):
        for k, v in docs[name].items():
            if isinstance(v, list):
                docs[name][k] = v[:8]
    docs["hand_track"]["samples"] = docs["hand_track"]["samples"][:3]
    for selector, name in [(2, "demonstration"), (3, "trajectory"), (4, "hand_track"), (5, "skill-dmp"),
                           (5, "skill-replay"), (6, "params")]:
        put("trajectory", name + ".json", bytes([selector]) + json.dumps(docs[name], separators=(",", ":")).encode())


def api_seeds():
    # api_fuzzer input: a flags byte (bits 0-2 method GET POST PUT PATCH DELETE HEAD OPTIONS GET,
    # 3 text/csv, 4 token, 5 Accept (6: csv, else msgpack), 7 body as upload), target, '\n', body.
    GET, POST, PUT, PATCH, DELETE = 0, 1, 2, 3, 4
    TOKEN = 16
    traj = "/v1/libraries/paper/skills/demo/trajectory"
    seeds = {
        "healthz": (GET, "/healthz", ""),
        "metrics": (GET, "/metrics", ""),
        "openapi": (GET, "/v1/openapi.json", ""),
        "trajectory": (GET, f"{traj}?start=0.4,-0.2,0.2&goal=0.5,0.1,0.25", ""),
        "trajectory_full": (GET, f"{traj}?start=0.4%2C-0.2%2C0.2&goal=0.5,0.1,0.25&version=1&duration=2.5&dt=0.02&format=csv", ""),
        "trajectory_orientation": (GET, f"{traj}?start=0.4,-0.2,0.2&goal=0.5,0.1,0.25&start_orientation=1,0,0,0"
                                        "&goal_orientation=0.7071,0,0.7071,0", ""),
        "trajectory_alias": (GET | 32, f"{traj}?start=0.4,-0.2,0.2&goal=0.5,0.1,0.25&alias=stable", ""),
        "trajectory_nan": (GET, f"{traj}?start=nan,0,0&goal=1e309,0,0", ""),
        "batch": (POST | TOKEN, f"{traj.rsplit('/', 1)[0]}/trajectories",
                  json.dumps({"requests": [{"start": [0.4, -0.2, 0.2], "goal": [0.5, 0.1, 0.25], "dt": 0.05}]})),
        "libraries": (GET, "/v1/libraries", ""),
        "create_library": (POST | TOKEN, "/v1/libraries", json.dumps({"name": "other", "description": "x"})),
        "library": (GET, "/v1/libraries/paper", ""),
        "export": (GET, "/v1/libraries/paper/export", ""),
        "delete_library": (DELETE | TOKEN, "/v1/libraries/other", ""),
        "skills": (GET, "/v1/libraries/paper/skills", ""),
        "skill": (GET, "/v1/libraries/paper/skills/demo", ""),
        "patch_skill": (PATCH | TOKEN, "/v1/libraries/paper/skills/demo", json.dumps({"description": "d", "tags": {"robot": "panda"}})),
        "versions": (GET, "/v1/libraries/paper/skills/demo/versions?limit=5", ""),
        "version": (GET, "/v1/libraries/paper/skills/demo/versions/1?include_skill=true", ""),
        "learn": (POST | TOKEN, "/v1/libraries/paper/skills/demo/versions", json.dumps({"demo": 1, "params": {"bases": 20, "orientation": "dmp"}})),
        "alias": (PUT | TOKEN, "/v1/libraries/paper/skills/demo/aliases/stable", json.dumps({"version": 1})),
        "unalias": (DELETE | TOKEN, "/v1/libraries/paper/skills/demo/aliases/stable", ""),
        "demos": (GET, "/v1/demos?limit=2&after=0", ""),
        "demo": (GET, "/v1/demos/1", ""),
        "track_csv": (GET, "/v1/demos/1/track?format=csv", ""),
        "delete_demo": (DELETE | TOKEN, "/v1/demos/1", ""),
        "job": (GET, "/v1/jobs/1", ""),
        "upload": (POST | TOKEN | 8 | 128, "/v1/demos?format=csv&name=seed&learn=paper/other&bases=25",
                   "t,x,y,z\n0,0.4,0,0.2\n0.5,0.45,0.05,0.25\n1,0.5,0.1,0.3\n"),
        "import": (POST | TOKEN, "/v1/libraries/import", json.dumps({"kind": "library_export", "library": {"name": "imported"}, "skills": []})),
        "traversal": (GET, "/v1/libraries/..%2F..%2Fetc/skills/%2e%2e/versions/1", ""),
    }
    for name, (flags, target, body) in seeds.items():
        put("api", name, bytes([flags]) + target.encode() + b"\n" + body.encode())


class Fb:
    """A forward-writing FlatBuffer builder, enough for a .tflite seed: tables, strings, vectors of
    scalars and of tables. Children follow their parents (uoffsets point forward)."""

    def __init__(self):
        self.buf = bytearray()
        self.pending = []

    def align(self, n):
        while len(self.buf) % n:
            self.buf.append(0)

    def finish(self, root, ident=b"TFL3"):
        self.buf += b"\0\0\0\0" + ident
        self.pending.append((0, root))
        while self.pending:
            at, obj = self.pending.pop(0)
            struct.pack_into("<I", self.buf, at, self.write(obj) - at)
        return bytes(self.buf)

    def write(self, obj):
        kind = obj[0]
        if kind == "str":
            self.align(4)
            pos = len(self.buf)
            self.buf += struct.pack("<I", len(obj[1])) + obj[1].encode() + b"\0"
            return pos
        if kind == "vec":  # ("vec", struct code, values)
            self.align(max(4, struct.calcsize(obj[1])))
            pos = len(self.buf)
            self.buf += struct.pack("<I", len(obj[2])) + b"".join(struct.pack("<" + obj[1], v) for v in obj[2])
            return pos
        if kind == "tables":
            self.align(4)
            pos = len(self.buf)
            self.buf += struct.pack("<I", len(obj[1]))
            for t in obj[1]:
                self.pending.append((len(self.buf), t))
                self.buf += b"\0\0\0\0"
            return pos
        # ("table", {field id: (struct code, value) or child object})
        fields = obj[1]
        layout, size = {}, 4
        for fid, v in sorted(fields.items()):
            n = struct.calcsize(v[0]) if isinstance(v[0], str) and v[0] not in ("str", "vec", "tables", "table") else 4
            size = (size + n - 1) // n * n
            layout[fid] = size
            size += n
        count = max(fields) + 1 if fields else 0
        self.align(2)
        vt = len(self.buf)
        self.buf += struct.pack("<HH", 4 + 2 * count, size) + b"".join(struct.pack("<H", layout.get(i, 0)) for i in range(count))
        self.align(4)
        pos = len(self.buf)
        self.buf += struct.pack("<i", pos - vt) + bytes(size - 4)
        for fid, v in fields.items():
            if v[0] in ("str", "vec", "tables", "table"):
                self.pending.append((pos + layout[fid], v))
            else:
                struct.pack_into("<" + v[0], self.buf, pos + layout[fid], v[1])
        return pos


def tflite_seeds():
    def tensor(name, shape, buffer):
        return ("table", {0: ("vec", "i", shape), 1: ("b", 0), 2: ("I", buffer), 3: ("str", name)})

    def floats(values):
        return ("table", {0: ("vec", "B", list(struct.pack(f"<{len(values)}f", *values)))})

    weights = [0.5, -0.25, 0.125, 1.0, -1.0, 0.75]  # [3, 1, 1, 2], OHWI
    model = ("table", {
        0: ("I", 3),
        1: ("tables", [("table", {0: ("b", 3), 2: ("i", 1), 3: ("i", 3)}), ("table", {0: ("b", 14), 2: ("i", 1), 3: ("i", 14)})]),
        2: ("tables", [("table", {
            0: ("tables", [tensor("input", [1, 4, 4, 2], 0), tensor("filter", [3, 1, 1, 2], 1), tensor("bias", [3], 2),
                           tensor("conv", [1, 4, 4, 3], 0), tensor("output", [1, 4, 4, 3], 0)]),
            1: ("vec", "i", [0]),
            2: ("vec", "i", [4]),
            3: ("tables", [
                ("table", {0: ("I", 0), 1: ("vec", "i", [0, 1, 2]), 2: ("vec", "i", [3]), 3: ("B", 1),
                           4: ("table", {0: ("b", 0), 1: ("i", 1), 2: ("i", 1), 3: ("b", 1)})}),
                ("table", {0: ("I", 1), 1: ("vec", "i", [3]), 2: ("vec", "i", [4])}),
            ]),
        })]),
        3: ("str", "mimic fuzz seed"),
        4: ("tables", [("table", {}), floats(weights), floats([0.1, 0.0, -0.1])]),
    })
    put("tflite", "conv_logistic.tflite", Fb().finish(model))


if __name__ == "__main__":
    shutil.rmtree(OUT, ignore_errors=True)
    with tempfile.TemporaryDirectory() as work:
        archive_seeds(work)
        bag_seeds(work)
    layout_seeds()
    trajectory_seeds()
    api_seeds()
    tflite_seeds()
    print("seeds in", OUT)
