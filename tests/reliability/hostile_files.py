"""Crafted files for tests/reliability/test_hostile_input.py, each made here from scratch or from a
committed seed (tests/fuzz/corpus), never committed themselves: the attacks of issue 35."""
import bz2
import io
import json
import os
import struct
import tarfile
import zipfile
import zlib


# --- rosbag v2 -------------------------------------------------------------------------------------

def _fields(header):
    out, p = {}, 0
    while p < len(header):
        n = struct.unpack_from("<I", header, p)[0]
        key, value = header[p + 4:p + 4 + n].split(b"=", 1)
        out[key] = value
        p += 4 + n
    return out


def _header(fields):
    return b"".join(struct.pack("<I", len(k) + 1 + len(v)) + k + b"=" + v for k, v in fields.items())


def bag_records(data, begin, end):
    """(position, fields, data) of each record between begin and end."""
    out, pos = [], begin
    while pos < end:
        hl = struct.unpack_from("<I", data, pos)[0]
        fields = _fields(data[pos + 4:pos + 4 + hl])
        dl = struct.unpack_from("<I", data, pos + 4 + hl)[0]
        out.append((pos, fields, data[pos + 8 + hl:pos + 8 + hl + dl]))
        pos += 8 + hl + dl
    return out


def _record(fields, payload):
    h = _header(fields)
    return struct.pack("<I", len(h)) + h + struct.pack("<I", len(payload)) + payload


def bag_with_a_lying_message_in_a_bz2_chunk(plain, inner_offset=21003, claimed=0x7FFFFFF0):
    """Finding 1: in the first chunk of an uncompressed bag, the message record at `inner_offset`
    of the chunk claims `claimed` bytes of data; the chunk is then compressed as bz2 (its records
    out of sight of a check that reads the file's bytes only), and the bag header's index_pos and
    the chunk infos' chunk_pos moved to where their records now are."""
    records = bag_records(plain, 13, len(plain))
    i = next(i for i, (_, f, _) in enumerate(records) if f[b"op"] == b"\x05")
    chunk_at, fields, inner = records[i]
    chunk_end = records[i + 1][0] if i + 1 < len(records) else len(plain)
    assert fields[b"compression"] == b"none"
    inner = bytearray(inner)
    hl = struct.unpack_from("<I", inner, inner_offset)[0]
    assert _fields(bytes(inner[inner_offset + 4:inner_offset + 4 + hl]))[b"op"] == b"\x02", "not a message record"
    struct.pack_into("<I", inner, inner_offset + 4 + hl, claimed)
    compressed = dict(fields)
    compressed[b"compression"] = b"bz2"  # "size" stays the decompressed size
    new_chunk = _record(compressed, bz2.compress(bytes(inner)))
    shift = len(new_chunk) - (chunk_end - chunk_at)
    out = bytearray(plain[:chunk_at] + new_chunk + plain[chunk_end:])
    for pos, f, payload in bag_records(bytes(out), 13, len(out)):
        key = {b"\x03": b"index_pos", b"\x06": b"chunk_pos"}.get(f[b"op"])
        if key and struct.unpack("<Q", f[key])[0] > chunk_at:
            f[key] = struct.pack("<Q", struct.unpack("<Q", f[key])[0] + shift)
            rebuilt = _record(f, payload)  # the same length: the field has a fixed size
            out[pos:pos + len(rebuilt)] = rebuilt
    return bytes(out)


# --- images ----------------------------------------------------------------------------------------

def _png_chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)


def png(width, height, color_type=2, bit_depth=8, level=6):
    """A valid PNG of zeros (color_type 2: RGB, 0: grey; bit_depth 8 or 16), made in pieces."""
    channels = 3 if color_type == 2 else 1
    row = b"\0" * (1 + channels * width * bit_depth // 8)  # filter byte + pixels
    z = zlib.compressobj(level)
    parts, rows_per_piece = [], max(1, (8 << 20) // len(row))
    for start in range(0, height, rows_per_piece):
        parts.append(z.compress(row * min(rows_per_piece, height - start)))
    parts.append(z.flush())
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + _png_chunk(b"IDAT", b"".join(parts)) + _png_chunk(b"IEND", b"")


def png_bomb(side):
    """A valid side x side RGB PNG of zeros: a few MB for 16384, 3 side^2 bytes decoded."""
    return png(side, side, level=1)


def depth_png(width=16, height=12):
    return png(width, height, color_type=0, bit_depth=16)


def jpeg_header(width, height):
    """The start of a baseline JPEG declaring width x height (no image data follows its header:
    a reader that checks the size first never needs any)."""
    sof = struct.pack(">BHHB", 8, height, width, 3) + b"\x01\x22\x00\x02\x11\x01\x03\x11\x01"
    return b"\xff\xd8" + b"\xff\xe0" + struct.pack(">H", 16) + b"JFIF\0\x01\x01\0\0\x01\0\x01\0\0" + \
        b"\xff\xc0" + struct.pack(">H", 2 + len(sof)) + sof + b"\xff\xd9"


def open3d_zip(color_name, color, depth, width=16, height=12):
    """An Open3D-layout recording in a zip: intrinsic.json, one colour and one depth frame."""
    buf = io.BytesIO()
    intrinsic = {"width": width, "height": height, "intrinsic_matrix": [15.0, 0, 0, 0, 15.0, 0, 8.0, 6.0, 1],
                 "depth_scale": 1000.0, "fps": 30.0}
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("rec/intrinsic.json", json.dumps(intrinsic))
        z.writestr(f"rec/color/{color_name}", color)
        z.writestr("rec/depth/000000.png", depth)
    return buf.getvalue()


# --- archives --------------------------------------------------------------------------------------

class _Zeros(io.RawIOBase):
    def __init__(self, size):
        self.left = size

    def readable(self):
        return True

    def readinto(self, b):
        n = min(len(b), self.left)
        b[:n] = b"\0" * n
        self.left -= n
        return n


def tar_gz_of_zeros(files, size):
    """`files` entries of `size` zero bytes in a tar.gz, made in pieces (a few hundred KB)."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz", compresslevel=1) as t:
        for i in range(files):
            info = tarfile.TarInfo(f"rec/color/{i:06d}.png")
            info.size = size
            t.addfile(info, io.BufferedReader(_Zeros(size), 1 << 20))
    return buf.getvalue()


def zip_with_a_name_clash():
    """A file and a folder of one name: `rec/color` is both."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        z.writestr("rec/color", b"a file where a folder will be")
        z.writestr("rec/color/000000.png", b"x")
    return buf.getvalue()


# --- text ------------------------------------------------------------------------------------------

def deep_json(depth):
    return "[" * depth + "]" * depth


def csv_rows(rows):
    """A demonstration CSV of `rows` rows, streamed into bytes."""
    out = io.BytesIO()
    out.write(b"t,x,y,z\n")
    for k in range(rows):
        out.write(b"%d.%03d,0.4,0.1,0.2\n" % (k // 1000, k % 1000))
    return out.getvalue()


def csv_with(value, row=3, rows=40):
    """A valid 40-row demonstration CSV whose x at data row `row` (0-based) is `value`."""
    lines = ["t,x,y,z"]
    for k in range(rows):
        x = value if k == row else f"{0.3 + 0.005 * k:.4f}"
        lines.append(f"{k / 20:.3f},{x},0.1,0.2")
    return ("\n".join(lines) + "\n").encode()


def file_bytes(path):
    with open(path, "rb") as f:
        return f.read()


__all__ = [name for name in dir() if not name.startswith("_") and name not in ("bz2", "io", "json", "os", "struct",
                                                                                 "tarfile", "zipfile", "zlib")]
