#pragma once
// An articulated right hand of realistic proportions (docs/recordings.md, "Synthesized recordings"): the skeleton that
// gives MediaPipe's 21 landmarks as ground truth, and the round cones, palm slab and forearm
// the renderer draws. Local frame: X distal, Y radial (thumb side), Z dorsal, wrist at the
// origin; centimetres inside, metres outside.
#include <array>
#include <vector>

#include <Eigen/Geometry>

namespace mimic::synth {

struct FingerAngles {  // degrees: abduction, then flexion at MCP, PIP, DIP
  double abduction = 0, mcp = 4, pip = 4, dip = 2;
};
struct ThumbAngles {  // degrees: radial and palmar abduction, curl direction, MCP and IP flexion
  double radial = 58, palmar = 18, roll = 55, mcp = 6, ip = 6;
};

struct HandPose {
  Eigen::Isometry3d wrist = Eigen::Isometry3d::Identity();  // hand frame -> base frame, metres
  std::array<FingerAngles, 4> fingers;                      // index, middle, ring, pinky
  ThumbAngles thumb;
};

// The grasp a script closes the hand into: a pinch (thumb and index pads touching) or a power
// grasp (the four fingers wrapped around a large object, about 7 cm across, the thumb opposed
// down its other side: thumb-index 9.5 cm, 1.4 cm less than the open hand's).
enum class Grip { pinch, power };
// Named poses: "spread" (open, thumb out: thumb-index 11 cm) and the grip, blended by `closure`
// in [0, 1] (0 spread, 1 the grip), each joint angle linearly.
HandPose shaped(const Eigen::Isometry3d& wrist, double closure, Grip grip = Grip::pinch);

struct Cone {  // a round cone between two points (metres, base frame)
  Eigen::Vector3d a, b;
  double ra, rb;
};

struct HandGeometry {
  std::array<Eigen::Vector3d, 21> landmarks;  // joint centres, MediaPipe's order, base frame
  std::array<std::vector<Cone>, 5> fingers;   // thumb, index, middle, ring, pinky
  Eigen::Isometry3d wrist;                    // for the palm slab
  // The forearm leaves the wrist backwards along the hand's heading on the table, rising 10 deg
  // towards the elbow whatever the wrist's pitch (a wrist bends), 70 cm: it leaves the frame.
  Cone forearm;
};

HandGeometry pose_geometry(const HandPose& pose);

}  // namespace mimic::synth
