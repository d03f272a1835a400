"""Accuracy of an extracted hand track against a synthesized recording's ground truth
(ground_truth.json from mimic synth): the issue's measures, as a dict."""
import json
import math


def quat_angle_deg(a, b):
    d = abs(sum(x * y for x, y in zip(a, b)))
    return math.degrees(2 * math.acos(min(1.0, d)))


def paper_orientation(p):
    """The paper's eq. 6 with atan2, roll made right-handed (learn/features/hand/hand_features.cpp): yaw, pitch,
    roll from the thumb tip (4), index tip (8) and wrist (0)."""
    t, i, w = p[4], p[8], p[0]
    yaw = math.atan2(i[0] - t[0], t[1] - i[1])
    pitch = math.atan2(w[2] - t[2], t[0] - w[0])
    roll = math.atan2(t[2] - i[2], t[1] - i[1])
    return yaw, pitch, roll


def quat_from_euler(yaw, pitch, roll):
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def palm_orientation(p):
    """learn/features/hand/hand_features.cpp's palm frame: x from the wrist to the middle of the index and
    pinky MCPs, z normal to the palm plane, as a quaternion (w, x, y, z)."""
    sub = lambda a, b: [a[k] - b[k] for k in range(3)]
    cross = lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    unit = lambda v: [x / math.sqrt(sum(y * y for y in v)) for x in v]
    forward = sub([(p[5][k] + p[17][k]) / 2 for k in range(3)], p[0])
    lateral = sub(p[5], p[17])
    x = unit(forward)
    z = unit(cross(forward, lateral))
    y = cross(z, x)
    m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1) * 2
        return ((0.25 * s), (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s)
    i = max(range(3), key=lambda k: m[k][k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1 + m[i][i] - m[j][j] - m[k][k]) * 2
    q = [0, 0, 0, 0]
    q[0] = (m[k][j] - m[j][k]) / s
    q[1 + i] = 0.25 * s
    q[1 + j] = (m[j][i] + m[i][j]) / s
    q[1 + k] = (m[k][i] + m[i][k]) / s
    return tuple(q)


def quat_mul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def quat_conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def against_truth_deg(pairs):
    """Mean angle between extracted orientations and the true hand rotations, after the best
    constant offset (a feature's frame is fixed to the hand, not equal to the skeleton's wrist
    frame): q_extracted = q_true * C, C the sign-aligned mean of q_true^-1 q_extracted."""
    offsets = [quat_mul(quat_conj(true), got) for got, true in pairs]
    ref, total = offsets[0], [0.0] * 4
    for o in offsets:
        sign = 1 if sum(a * b for a, b in zip(o, ref)) >= 0 else -1
        total = [t + sign * v for t, v in zip(total, o)]
    n = math.sqrt(sum(v * v for v in total))
    c = tuple(v / n for v in total)
    return sum(quat_angle_deg(got, quat_mul(true, c)) for got, true in pairs) / len(pairs)


def evaluate(track, truth):
    frames = truth["frames"]
    by_t = {round(f["t"], 6): f for f in frames}
    errors = [[], [], []]
    joint_errors = [[], [], []]
    orient = []
    versus_truth = []
    grasp_mismatch_far = 0
    transitions = [i for i in range(1, len(frames)) if frames[i]["grasp"] != frames[i - 1]["grasp"]]
    matched = 0
    for k, s in enumerate(track["samples"]):
        f = by_t.get(round(s["t"], 6))
        if f is None or not (s["valid"] or s["interpolated"]):
            continue
        matched += 1
        idx = frames.index(f)
        if f["visible_wrist"] is not None:
            for a in range(3):
                errors[a].append(abs(s["wrist"][a] - f["visible_wrist"][a]))
        for a in range(3):
            joint_errors[a].append(abs(s["wrist"][a] - f["wrist"][a]))
        # The same feature computed on the true joint centres.
        want = palm_orientation(f["landmarks"]) if track["orientation_feature"] == "palm" else \
            quat_from_euler(*paper_orientation(f["landmarks"]))
        orient.append(quat_angle_deg(s["hand"], want))
        versus_truth.append((s["hand"], f["hand"]))
        if s["grasp"] != f["grasp"] and all(abs(idx - t) > 1 and abs(idx - (t - 1)) > 1 for t in transitions):
            grasp_mismatch_far += 1
    mean = lambda v: sum(v) / len(v) if v else float("nan")
    return {
        "frames": len(frames),
        "matched": matched,
        "wrist_mean_cm": [mean(e) * 100 for e in errors],
        "wrist_max_cm": [max(e) * 100 if e else float("nan") for e in errors],
        "wrist_joint_mean_cm": [mean(e) * 100 for e in joint_errors],
        "orientation_mean_deg": mean(orient),
        "orientation_vs_true_rotation_mean_deg": against_truth_deg(versus_truth) if versus_truth else float("nan"),
        "grasp_mismatches_away_from_transitions": grasp_mismatch_far,
        "grasp_transitions": len(transitions),
    }


if __name__ == "__main__":
    import sys
    print(json.dumps(evaluate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))), indent=1))
