#include "learn/synth/articulated_hand.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mimic::synth {
namespace {

constexpr double kCm = 0.01;
double rad(double deg) { return deg * std::numbers::pi / 180; }

struct FingerSpec {
  Eigen::Vector3d mcp;  // cm
  double splay;         // deg
  double length[3];     // cm
  double radius[4];     // cm
};
// docs/recordings.md, "Synthesized recordings".
const FingerSpec kFingers[4] = {
    {{8.6, 2.45, 0}, 7, {3.9, 2.3, 2.0}, {1.00, 0.88, 0.78, 0.70}},
    {{9.0, 0.45, 0}, 0, {4.4, 2.7, 2.1}, {1.02, 0.90, 0.80, 0.72}},
    {{8.5, -1.5, 0}, -6, {4.0, 2.5, 2.0}, {0.96, 0.85, 0.75, 0.68}},
    {{7.6, -3.3, 0}, -13, {3.2, 1.9, 1.8}, {0.86, 0.75, 0.67, 0.60}},
};
const Eigen::Vector3d kThumbCmc(2.4, 2.3, -0.8);
const double kThumbLength[3] = {4.2, 3.2, 2.8};
const double kThumbRadius[4] = {1.45, 1.10, 0.98, 0.86};

Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d rot_y(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

FingerAngles blend(const FingerAngles& a, const FingerAngles& b, double t) {
  return {a.abduction + (b.abduction - a.abduction) * t, a.mcp + (b.mcp - a.mcp) * t, a.pip + (b.pip - a.pip) * t,
          a.dip + (b.dip - a.dip) * t};
}
ThumbAngles blend(const ThumbAngles& a, const ThumbAngles& b, double t) {
  return {a.radial + (b.radial - a.radial) * t, a.palmar + (b.palmar - a.palmar) * t, a.roll + (b.roll - a.roll) * t,
          a.mcp + (b.mcp - a.mcp) * t, a.ip + (b.ip - a.ip) * t};
}

// Joint positions (cm, hand frame) of one finger: MCP, PIP, DIP, TIP. Flexion turns the
// distal direction towards the palm (-Z) about the finger's own lateral axis.
std::array<Eigen::Vector3d, 4> finger_chain(const FingerSpec& f, const FingerAngles& a) {
  const Eigen::Matrix3d base = rot_z(rad(f.splay + a.abduction));
  std::array<Eigen::Vector3d, 4> j;
  j[0] = f.mcp;
  double flex = 0;
  const double angles[3] = {a.mcp, a.pip, a.dip};
  for (int s = 0; s < 3; ++s) {
    flex += angles[s];
    j[s + 1] = j[s] + base * rot_y(rad(flex)) * Eigen::Vector3d::UnitX() * f.length[s];
  }
  return j;
}

// The thumb: CMC, MCP, IP, TIP. The metacarpal leaves the CMC turned radially (about Z) and
// palmarly (towards -Z); MCP and IP flex about an axis normal to it, turned by `roll`.
std::array<Eigen::Vector3d, 4> thumb_chain(const ThumbAngles& t) {
  const Eigen::Vector3d d0 = (rot_z(rad(t.radial)) * Eigen::AngleAxisd(rad(t.palmar), Eigen::Vector3d::UnitY()) *
                              Eigen::Vector3d::UnitX()).normalized();
  Eigen::Vector3d axis = d0.cross(-Eigen::Vector3d::UnitZ()).normalized();
  axis = Eigen::AngleAxisd(rad(t.roll - 90), d0) * axis;
  std::array<Eigen::Vector3d, 4> j;
  j[0] = kThumbCmc;
  j[1] = j[0] + d0 * kThumbLength[0];
  const Eigen::Vector3d d1 = Eigen::AngleAxisd(rad(t.mcp), axis) * d0;
  j[2] = j[1] + d1 * kThumbLength[1];
  const Eigen::Vector3d d2 = Eigen::AngleAxisd(rad(t.ip), axis) * d1;
  j[3] = j[2] + d2 * kThumbLength[2];
  return j;
}

const FingerAngles kSpreadFingers[4] = {{8, 4, 4, 2}, {0, 4, 4, 2}, {-8, 4, 4, 2}, {-16, 4, 4, 2}};
const ThumbAngles kSpreadThumb{58, 18, 55, 6, 6};
const FingerAngles kPinchIndex{0, 40.7, 47.7, 21.0};
const FingerAngles kPinchOthers[3] = {{0, 30, 40, 18}, {-4, 34, 44, 20}, {-10, 38, 46, 20}};
// The power grasp: every finger flexed about 30 deg at the MCP, 45 at the PIP, 30 at the DIP (the
// fingertips 6 cm below the palm), the thumb turned palmarly 75 deg, down the object's near side.
const FingerAngles kPowerFingers[4] = {{0, 30, 45, 30}, {0, 32, 47, 30}, {-3, 34, 48, 30}, {-8, 36, 48, 28}};
const ThumbAngles kPowerThumb{65, 75, 55, 10, 10};

// The thumb that brings its tip onto the index tip of the pinch (pads 1.56 cm apart), found once
// by coordinate descent over the thumb's angles.
ThumbAngles solve_pinch_thumb() {
  const auto index_tip = finger_chain(kFingers[0], kPinchIndex)[3];
  ThumbAngles t{24, 34, 60, 16, 15};
  const auto cost = [&](const ThumbAngles& c) { return std::abs((thumb_chain(c)[3] - index_tip).norm() - 1.56); };
  double step = 8;
  for (int iter = 0; iter < 400 && step > 1e-3; ++iter) {
    bool improved = false;
    for (double ThumbAngles::*angle : {&ThumbAngles::radial, &ThumbAngles::palmar, &ThumbAngles::mcp, &ThumbAngles::ip}) {
      for (double sgn : {1.0, -1.0}) {
        ThumbAngles c = t;
        c.*angle += sgn * step;
        if (cost(c) < cost(t)) t = c, improved = true;
      }
    }
    if (!improved) step /= 2;
  }
  return t;
}

}  // namespace

HandPose shaped(const Eigen::Isometry3d& wrist, double closure, Grip grip) {
  static const ThumbAngles pinch_thumb = solve_pinch_thumb();
  const double c = std::clamp(closure, 0.0, 1.0);
  HandPose p;
  p.wrist = wrist;
  if (grip == Grip::power) {
    for (int f = 0; f < 4; ++f) p.fingers[f] = blend(kSpreadFingers[f], kPowerFingers[f], c);
    p.thumb = blend(kSpreadThumb, kPowerThumb, c);
    return p;
  }
  p.fingers[0] = blend(kSpreadFingers[0], kPinchIndex, c);
  for (int f = 1; f < 4; ++f) p.fingers[f] = blend(kSpreadFingers[f], kPinchOthers[f - 1], c);
  p.thumb = blend(kSpreadThumb, pinch_thumb, c);
  return p;
}

HandGeometry pose_geometry(const HandPose& pose) {
  HandGeometry g;
  g.wrist = pose.wrist;
  const auto to_base = [&](const Eigen::Vector3d& cm) { return Eigen::Vector3d(pose.wrist * (cm * kCm)); };
  g.landmarks[0] = to_base(Eigen::Vector3d::Zero());
  Eigen::Vector3d heading = pose.wrist.linear().col(0);
  heading.z() = 0;
  heading = heading.norm() > 1e-6 ? heading.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d back = (-heading * std::cos(rad(10)) + Eigen::Vector3d::UnitZ() * std::sin(rad(10))).normalized();
  const Eigen::Vector3d start = to_base({-0.8, 0, -0.25});
  // Round, 2.4 to 3.3 cm: about the forearm's width seen from above (5.7 cm at the wrist).
  g.forearm = {start, start + back * 0.70, 0.024, 0.033};
  const auto thumb = thumb_chain(pose.thumb);
  for (int k = 0; k < 4; ++k) g.landmarks[1 + k] = to_base(thumb[k]);
  for (int s = 0; s < 3; ++s)
    g.fingers[0].push_back({to_base(thumb[s]), to_base(thumb[s + 1]), kThumbRadius[s] * kCm, kThumbRadius[s + 1] * kCm});
  // The thenar cone: from inside the palm to the thumb's CMC.
  g.fingers[0].push_back({to_base({0.8, 1.2, -0.9}), to_base(thumb[0]), 1.6 * kCm, kThumbRadius[0] * kCm});
  for (int f = 0; f < 4; ++f) {
    const auto j = finger_chain(kFingers[f], pose.fingers[f]);
    for (int k = 0; k < 4; ++k) g.landmarks[5 + 4 * f + k] = to_base(j[k]);
    for (int s = 0; s < 3; ++s) {
      Eigen::Vector3d b = j[s + 1];
      if (s == 2) b -= (j[3] - j[2]).normalized() * (kFingers[f].radius[3] - 0.1);  // the tip ends at the pad
      g.fingers[f + 1].push_back({to_base(j[s]), to_base(b), kFingers[f].radius[s] * kCm, kFingers[f].radius[s + 1] * kCm});
    }
  }
  return g;
}

}  // namespace mimic::synth
