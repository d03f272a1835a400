#pragma once
// Scripted hand motions for synthesized demonstrations: keyframes (wrist position, yaw, pitch,
// roll, hand closure) joined by minimum-jerk segments and sampled at a frame rate.
#include <vector>

#include "learn/synth/articulated_hand.hpp"
#include "learn/synth/renderer.hpp"

namespace mimic::synth {

struct Keyframe {
  double t;                 // seconds
  Eigen::Vector3d wrist;    // metres, base frame (table z = 0)
  double yaw, pitch, roll;  // degrees: R = Rz(yaw) Ry(pitch) Rx(roll) of the hand frame
  double closure;           // 0 spread, 1 the script's grip
};

struct ScriptFrame {
  double t;
  HandPose pose;
  double closure;
  // The true grasp (ground_truth.json "grasp"; docs/grasp.md, "When the gripper closes"): the
  // hand holds the object from the end of its closing motion (the grip made: the fingers and the
  // wrist at rest at the keyframe, as every keyframe's minimum-jerk segments are) until halfway
  // through its opening (closure 0.5, every joint halfway).
  bool held = false;
  bool grasp() const { return held; }
};

std::vector<ScriptFrame> sample_script(const std::vector<Keyframe>& keys, double fps, Grip grip = Grip::pinch);

// The paper's demonstration (camera 1 m above the table): from right above a sponge lying at
// 40 deg yaw, down to it, pinch, carry it over a cup, place it into a box sloped at 50 deg pitch,
// release, up over the box.
std::vector<Keyframe> paper_keyframes();
// The paper's objects, per frame: the sponge (9 x 6 x 4 cm, at 40 deg yaw under the first pinch;
// carried between the fingertips while pinched; dropped into the box at the release), the cup
// midway under the carry, and the box (low walls, floor sloped 50 deg) under the release.
std::vector<std::vector<SceneBox>> paper_scene(const std::vector<ScriptFrame>& frames);

// Random smooth motions within the camera's view, poses and grasps, from a seed.
std::vector<Keyframe> random_keyframes(unsigned seed, double duration);

// A power grasp (sample it with Grip::power): the open hand comes down over a box 7 cm across and
// 9 cm tall, wraps its fingers around it in 0.3 s (the thumb-index distance changes by 1.4 cm),
// lifts and carries it 26 cm to the side turning 25 deg, sets it down, lets go and rises.
std::vector<Keyframe> power_keyframes();
// Its object: the box on the table under the open hand, in the hand while it holds it (closure
// >= 0.5), where it was set down after.
std::vector<std::vector<SceneBox>> power_scene(const std::vector<ScriptFrame>& frames);

}  // namespace mimic::synth
