#include "learn/synth/scripts.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

namespace mimic::synth {
namespace {
double rad(double d) { return d * std::numbers::pi / 180; }
double min_jerk(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }
}  // namespace

std::vector<ScriptFrame> sample_script(const std::vector<Keyframe>& keys, double fps, Grip grip) {
  std::vector<ScriptFrame> out;
  if (keys.empty()) return out;
  const double end = keys.back().t;
  const int n = static_cast<int>(std::floor(end * fps + 1e-9)) + 1;
  std::size_t k = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i / fps;
    while (k + 2 < keys.size() && t > keys[k + 1].t) ++k;
    const Keyframe& a = keys[k];
    const Keyframe& b = keys[std::min(k + 1, keys.size() - 1)];
    const double s = b.t > a.t ? min_jerk(std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0)) : 0;
    const auto lerp = [&](double x, double y) { return x + (y - x) * s; };
    Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();
    wrist.translation() = a.wrist + (b.wrist - a.wrist) * s;
    wrist.linear() = (Eigen::AngleAxisd(rad(lerp(a.yaw, b.yaw)), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(rad(lerp(a.pitch, b.pitch)), Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(rad(lerp(a.roll, b.roll)), Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    const double closure = lerp(a.closure, b.closure);
    // Closing: held once the segment has ended (the grip made); otherwise (opening, or holding
    // one grip) held while at least halfway closed.
    const bool held = b.closure > a.closure ? t >= b.t - 1e-9 && closure >= 0.5 : closure >= 0.5;
    out.push_back({t, shaped(wrist, closure, grip), closure, held});
  }
  return out;
}

std::vector<Keyframe> paper_keyframes() {
  // Camera above (0.45, 0, 1.0); the forearm comes in from -x. The hand starts right above the
  // sponge and ends right above the box, as a robot starts over its pick and ends over its place
  // (a generalized DMP then keeps the descent onto the sponge nearly vertical); start and end
  // differ by (0.03, 0.50, 0.07) m, the middle of the paper's three new start/goal pairs.
  return {
      {0.0, {0.40, -0.26, 0.21}, 40, 10, 0, 0},    // over the sponge, turned to its 40 deg
      {1.3, {0.40, -0.26, 0.125}, 40, 15, 0, 0},   // down to it
      {1.5, {0.40, -0.26, 0.125}, 40, 15, 0, 1},   // pinch
      {2.5, {0.41, -0.15, 0.24}, 20, 0, 0, 1},     // lift
      {3.7, {0.43, 0.02, 0.27}, 0, 0, 0, 1},       // over the cup
      // Into the box sloped at 50 deg: the hand pitches 30 deg. MediaPipe loses pinches pitched
      // 45-60 deg down (docs/recordings.md, "Synthesized recordings"); measured on the first version of this script, at
      // 40 deg the grasp flag and at 50 deg also the wrist (2.02 cm max) left the accuracy targets.
      {4.9, {0.44, 0.23, 0.17}, 0, 30, 0, 1},
      {5.5, {0.44, 0.23, 0.17}, 0, 30, 0, 1},      // hold
      {5.9, {0.44, 0.23, 0.17}, 0, 30, 0, 0},      // release
      {6.9, {0.43, 0.24, 0.28}, 0, 10, 0, 0},      // up, over the box
  };
}

std::vector<std::vector<SceneBox>> paper_scene(const std::vector<ScriptFrame>& frames) {
  const auto box = [](Eigen::Vector3d centre, double yaw_deg, double pitch_deg, Eigen::Vector3d half, Eigen::Vector3d rgb) {
    SceneBox b;
    b.pose.translation() = centre;
    b.pose.linear() = (Eigen::AngleAxisd(rad(yaw_deg), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rad(pitch_deg), Eigen::Vector3d::UnitY())).toRotationMatrix();
    b.half = half;
    b.colour = rgb / 255.0;
    return b;
  };
  const auto pads = [](const ScriptFrame& f) {
    const auto g = pose_geometry(f.pose);
    return Eigen::Vector3d(0.5 * (g.landmarks[4] + g.landmarks[8]));
  };
  const Eigen::Vector3d sponge_half(0.045, 0.03, 0.02), yellow(225, 200, 70);
  std::size_t pick = frames.size(), release = frames.size();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (pick == frames.size() && frames[i].closure >= 0.5) pick = i;
    if (pick < frames.size() && release == frames.size() && i > pick && frames[i].closure < 0.5) release = i;
  }
  // The box where the pinch opens (low walls, so the fingers stay in view; the floor sloped
  // 50 deg), the cup midway under the carry.
  std::vector<SceneBox> fixed;
  if (pick < frames.size() && release < frames.size()) {
    const Eigen::Vector3d drop = pads(frames[release]), from = pads(frames[pick]);
    const Eigen::Vector3d b(drop.x() + 0.05, drop.y(), 0);
    const Eigen::Vector3d wood(160, 120, 80), floor(140, 105, 70);
    fixed = {
        box(Eigen::Vector3d(0.5 * (from.x() + drop.x()), 0.5 * (from.y() + drop.y()), 0.05), 0, 0, {0.035, 0.035, 0.05},
            {215, 215, 225}),
        box(b + Eigen::Vector3d(-0.08, 0, 0.025), 0, 0, {0.0035, 0.10, 0.025}, wood),  // walls
        box(b + Eigen::Vector3d(0.08, 0, 0.025), 0, 0, {0.0035, 0.10, 0.025}, wood),
        box(b + Eigen::Vector3d(0, -0.10, 0.025), 0, 0, {0.08, 0.0035, 0.025}, wood),
        box(b + Eigen::Vector3d(0, 0.10, 0.025), 0, 0, {0.08, 0.0035, 0.025}, wood),
        box(b + Eigen::Vector3d(0, 0, 0.03), 0, 50, {0.045, 0.095, 0.004}, floor),  // the floor, sloped 50 deg
    };
  }
  std::vector<std::vector<SceneBox>> out(frames.size(), fixed);
  if (pick == frames.size()) return out;
  const Eigen::Vector3d start = pads(frames[pick]);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    Eigen::Vector3d at;
    double yaw = 40;
    if (i < pick) {
      at = {start.x(), start.y(), sponge_half.z()};
    } else if (i < release) {
      at = pads(frames[i]) - Eigen::Vector3d(0, 0, sponge_half.z());
      const Eigen::Vector3d heading = frames[i].pose.wrist.linear().col(0);
      yaw = std::atan2(heading.y(), heading.x()) * 180 / std::numbers::pi;
    } else {
      const Eigen::Vector3d drop = pads(frames[std::min(release, frames.size() - 1)]);
      at = {drop.x(), drop.y(), 0.045};
      yaw = 0;
    }
    out[i].push_back(box(at, yaw, 0, sponge_half, yellow));
  }
  return out;
}

std::vector<Keyframe> power_keyframes() {
  // The box's centre 9 cm ahead of the wrist and 7 cm below it (kPowerHold): the palm rests on
  // its top, the fingertips reach down its far side, the thumb down its near side.
  return {
      {0.0, {0.33, -0.13, 0.24}, 0, 5, 0, 0},     // above the box, open
      {1.2, {0.35, -0.12, 0.115}, 0, 0, 0, 0},    // down onto it
      {1.5, {0.35, -0.12, 0.115}, 0, 0, 0, 1},    // wrap (0.3 s)
      {2.5, {0.37, 0.00, 0.22}, 10, 0, 0, 1},     // lift
      {3.6, {0.38, 0.14, 0.115}, 25, 0, 0, 1},    // carry to the side, set it down
      {3.9, {0.38, 0.14, 0.115}, 25, 0, 0, 0},    // let go (0.3 s)
      {4.8, {0.37, 0.14, 0.24}, 25, 5, 0, 0},     // rise
  };
}

std::vector<std::vector<SceneBox>> power_scene(const std::vector<ScriptFrame>& frames) {
  const Eigen::Vector3d hold(0.09, 0, -0.07), half(0.035, 0.035, 0.045), colour = Eigen::Vector3d(70, 110, 200) / 255;
  const auto in_hand = [&](const ScriptFrame& f) {
    SceneBox b;
    b.pose = f.pose.wrist * Eigen::Translation3d(hold);
    b.half = half;
    b.colour = colour;
    return b;
  };
  std::vector<std::vector<SceneBox>> out(frames.size());
  std::size_t pick = frames.size();
  for (std::size_t i = 0; i < frames.size() && pick == frames.size(); ++i)
    if (frames[i].grasp()) pick = i;
  if (pick == frames.size()) return out;
  std::optional<SceneBox> set_down;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i < pick) out[i].push_back(in_hand(frames[pick]));  // where the hand will take it
    else if (frames[i].grasp() && !set_down) out[i].push_back(in_hand(frames[i]));
    else {
      if (!set_down) set_down = in_hand(frames[i - 1]);
      out[i].push_back(*set_down);
    }
  }
  return out;
}

std::vector<Keyframe> random_keyframes(unsigned seed, double duration) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(0.30, 0.55), y(-0.15, 0.15), z(0.13, 0.26), yaw(-60, 90), pitch(-20, 25),
      roll(-30, 30), gap(0.8, 1.6);
  std::bernoulli_distribution pinch(0.4);
  std::vector<Keyframe> keys;
  double t = 0, closure = 0;
  while (t <= duration) {
    keys.push_back({t, {x(rng), y(rng), z(rng)}, yaw(rng), pitch(rng), roll(rng), closure});
    closure = pinch(rng) ? 1 : 0;
    t += gap(rng);
  }
  if (keys.size() < 2) keys.push_back({duration, keys[0].wrist, keys[0].yaw, keys[0].pitch, keys[0].roll, 0});
  return keys;
}

}  // namespace mimic::synth
