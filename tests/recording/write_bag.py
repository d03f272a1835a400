#!/usr/bin/python3
"""Writes a RealSense-style .bag (rosbag v2) with Debian's python3-rosbag, an independent writer,
in realsense-viewer's topic layout: /file_version, the depth units option (either spelling),
Depth_0 and Color_0 camera_info, the depth -> color extrinsics (Color_0/tf/0), image/data
messages with the float32 depth_units librealsense >= 2.49 appends, unaligned depth.
usage: write_bag.py RAW_FOLDER OUT.bag [--compression none|lz4|bz2] [--encoding rgb8|bgr8|yuv422]
       [--old-units-topic] [--no-depth] [--frames N] [--backwards-time] [--fps F] [--stream-info]
       [--two-clocks] [--depth-late S] [--units-option U]
--fps F: frames stamped F per second; --stream-info: realsense_msgs/StreamInfo on each stream's
info topic (its fps); --two-clocks: as a D435 at 6 fps wrote librealsense's own test file, the
depth stream's header stamps 102 ms after colour's (another sensor clock) and its bag time 54 ms
after; --depth-late S: depth S seconds after colour in both clocks; --units-option U: the Depth
Units option says U (depth written in those units) while each frame's appended units say 0.001.
RAW_FOLDER: make_test_recording --raw output (640x480 color; depth 640x480 or 320x240), or any
colour size that RAW_FOLDER/camera.json gives as width and height (depth full or half size)."""
import argparse
import json
import io
import os
import struct

import genpy
import rosbag
from geometry_msgs.msg import Transform
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Float32, UInt32

ap = argparse.ArgumentParser()
ap.add_argument("raw")
ap.add_argument("out")
ap.add_argument("--compression", default="none")
ap.add_argument("--encoding", default="rgb8")
ap.add_argument("--old-units-topic", action="store_true")
ap.add_argument("--no-depth", action="store_true")
ap.add_argument("--frames", type=int, default=0)
ap.add_argument("--backwards-time", action="store_true")
ap.add_argument("--fps", type=float, default=0)
ap.add_argument("--stream-info", action="store_true")
ap.add_argument("--two-clocks", action="store_true")
ap.add_argument("--depth-late", type=float, default=0)
ap.add_argument("--units-option", type=float, default=0.001)
a = ap.parse_args()

names = sorted(f[:-4] for f in os.listdir(os.path.join(a.raw, "color")) if f.endswith(".rgb"))
if a.frames:
    names = names[: a.frames]
# The colour camera and the baseline: camera.json (mimic synth --layout raw) or the test recording's.
cam = {"fx": 600.0, "cx": 320.0, "cy": 240.0, "baseline": 0.015, "fps": 30.0, "width": 640, "height": 480}
if os.path.exists(os.path.join(a.raw, "camera.json")):
    cam.update(json.load(open(os.path.join(a.raw, "camera.json"))))
if a.fps:
    cam["fps"] = a.fps
cw, ch = cam["width"], cam["height"]
depth_bytes = os.path.getsize(os.path.join(a.raw, "depth", names[0] + ".u16"))
dw, dh = (cw, ch) if depth_bytes == cw * ch * 2 else (cw // 2, ch // 2)
dfx = cam["fx"] * dw / cw

STATIC = genpy.Time(0, 1)
DEPTH, COLOR = "/device_0/sensor_0/Depth_0", "/device_0/sensor_1/Color_0"


def info(w, h, fx, cx, cy, model):
    m = CameraInfo()
    m.header.frame_id = "1"
    m.width, m.height = w, h
    m.distortion_model = model
    m.D = [0.0] * 5
    m.K = [fx, 0, cx, 0, fx, cy, 0, 0, 1]
    m.R = [1, 0, 0, 0, 1, 0, 0, 0, 1]
    m.P = [fx, 0, cx, 0, 0, fx, cy, 0, 0, 0, 1, 0]
    return m


class StreamInfo:
    """realsense_msgs/StreamInfo, which Debian does not package: written raw."""
    _type = "realsense_msgs/StreamInfo"
    _md5sum = "311d7e24eac31bb87271d041bf70ff7d"
    _full_text = "uint32 fps\nstring encoding\nbool is_recommended\n"
    _has_header = False


def stream_info(fps, encoding):
    data = struct.pack("<I", int(fps)) + struct.pack("<I", len(encoding)) + encoding.encode() + b"\x01"
    return (StreamInfo._type, data, StreamInfo._md5sum, None, StreamInfo)


def image_raw(w, h, encoding, step, data, stamp, seq):
    m = Image()
    m.header.seq, m.header.stamp, m.header.frame_id = seq, stamp, "1"
    m.width, m.height, m.encoding, m.is_bigendian, m.step, m.data = w, h, encoding, 0, step, data
    buf = io.BytesIO()
    m.serialize(buf)
    return (m._type, buf.getvalue() + struct.pack("<f", 0.001), m._md5sum, None, Image)


def rescaled(depth_bytes, units):
    """Depth in millimetres rewritten in `units` metres per count."""
    values = struct.unpack(f"<{len(depth_bytes) // 2}H", depth_bytes)
    return struct.pack(f"<{len(values)}H", *(min(65535, round(v * 0.001 / units)) for v in values))


with rosbag.Bag(a.out, "w", compression=a.compression) as bag:
    bag.write("/file_version", UInt32(4), STATIC)
    units_topic = "/device_0/sensor_0/option/Depth Units/value" if a.old_units_topic else "/device_0/sensor_0/option/Depth_Units/value"
    bag.write(units_topic, Float32(a.units_option), STATIC)
    if a.stream_info:
        bag.write(DEPTH + "/info", stream_info(cam["fps"], "z16"), STATIC, raw=True)
        bag.write(COLOR + "/info", stream_info(cam["fps"], a.encoding), STATIC, raw=True)
    bag.write(DEPTH + "/info/camera_info", info(dw, dh, dfx, cam["cx"] * dw / cw, cam["cy"] * dw / cw, "Brown Conrady"), STATIC)
    bag.write(COLOR + "/info/camera_info", info(cw, ch, cam["fx"], cam["cx"], cam["cy"], "Inverse Brown Conrady"), STATIC)
    tf = Transform()
    tf.translation.x, tf.translation.y, tf.translation.z = cam["baseline"], 0.0, 0.0
    tf.rotation.x, tf.rotation.y, tf.rotation.z, tf.rotation.w = 0.0, 0.0, 0.0, -1.0  # -q: the same rotation
    bag.write(COLOR + "/tf/0", tf, STATIC)
    for k, name in enumerate(names):
        seconds = k / cam["fps"]
        if a.backwards_time and k == len(names) // 2:
            seconds = (k - 3) / cam["fps"]
        stamp = genpy.Time.from_sec(1000.0 + seconds)
        t = genpy.Time.from_sec(0.5 + k / cam["fps"])  # bag time keeps order; only header.stamp goes back
        rgb = open(os.path.join(a.raw, "color", name + ".rgb"), "rb").read()
        if a.encoding == "bgr8":
            rgb = b"".join(rgb[i + 2:i + 3] + rgb[i + 1:i + 2] + rgb[i:i + 1] for i in range(0, len(rgb), 3))
        step = cw * 3 if a.encoding in ("rgb8", "bgr8") else cw * 2
        if a.encoding == "yuv422":
            rgb = bytes(cw * ch * 2)
        bag.write(COLOR + "/image/data", image_raw(cw, ch, a.encoding, step, rgb, stamp, k), t, raw=True)
        if not a.no_depth:
            depth = open(os.path.join(a.raw, "depth", name + ".u16"), "rb").read()
            if a.units_option != 0.001:
                depth = rescaled(depth, a.units_option)
            header_late, bag_late = (0.102, 0.054) if a.two_clocks else (a.depth_late, a.depth_late + 0.002)
            depth_stamp = genpy.Time.from_sec(1000.0 + seconds + header_late)
            bag.write(DEPTH + "/image/data", image_raw(dw, dh, "mono16", dw * 2, depth, depth_stamp, k),
                      genpy.Time.from_sec(0.5 + k / cam["fps"] + bag_late), raw=True)
