#!/usr/bin/python3
"""Writes examples/pick-and-place.csv: a 4 s, 30 Hz demonstration in the spirit of the paper's
task (pick a sponge lying at 40 deg yaw, lift over a cup, place into a box sloped at 50 deg),
with 1 mm of hand tremor so that the mean filter has work to do. Deterministic (fixed seed).
Columns: t,x,y,z,qw,qx,qy,qz,grip; the quaternion is the gripper's, q_d = q_h * q_y(pi/2)."""
import math
import pathlib
import random

random.seed(2024)
DEG = math.pi / 180
T, RATE = 4.0, 30


def min_jerk(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10 - 15 * s + 6 * s * s)


def euler_zyx(yaw, pitch, roll):  # the paper's expanded formula, (w, x, y, z)
    cf, sf = math.cos(roll / 2), math.sin(roll / 2)
    ct, st = math.cos(pitch / 2), math.sin(pitch / 2)
    cp, sp = math.cos(yaw / 2), math.sin(yaw / 2)
    return (cf * ct * cp + sf * st * sp, sf * ct * cp - cf * st * sp,
            cf * st * cp + sf * ct * sp, cf * ct * sp - sf * st * cp)


def mul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return (w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2)


q_y90 = (math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0)
start, goal = (0.45, -0.30, 0.20), (0.50, 0.20, 0.30)
rows = ["# Mimic example demonstration (synthetic): pick, carry over a cup, place in a sloped box",
        "t,x,y,z,qw,qx,qy,qz,grip"]
n = int(T * RATE)
for i in range(n + 1):
    t = T * i / n
    s = t / T
    # Pick (0 - 15 %), carry (15 - 85 %), place.
    carry = min_jerk((s - 0.15) / 0.7)
    lift = math.sin(math.pi * carry) ** 2 * 0.18
    p = [start[k] + (goal[k] - start[k]) * carry for k in range(3)]
    p[2] += lift - 0.03 * math.sin(math.pi * min(s / 0.15, 1.0)) ** 2  # dip to grasp
    p = [v + random.gauss(0, 0.001) for v in p]
    yaw = 40 * DEG * (1 - carry)
    pitch = 50 * DEG * min_jerk((s - 0.5) / 0.35)
    q = mul(euler_zyx(yaw, pitch, 0.0), q_y90)
    grip = 1 if 0.12 < s < 0.9 else 0
    rows.append(f"{t:.6f},{p[0]:.6f},{p[1]:.6f},{p[2]:.6f},"
                f"{q[0]:.8f},{q[1]:.8f},{q[2]:.8f},{q[3]:.8f},{grip}")
out = pathlib.Path(__file__).resolve().parent.parent / "examples" / "pick-and-place.csv"
out.write_text("\n".join(rows) + "\n")
print(f"wrote {out} ({n + 1} samples)")
