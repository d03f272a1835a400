#include "client/demo_overlay.hpp"

#include <limits>

#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json_codec.hpp"
#include "learn/recording/trajectory_csv.hpp"

namespace mimic::cli {
namespace {

void scale_time(sim::DemoOverlay& d, double duration, const std::string& path) {
  if (d.t.size() < 2 || !(d.t.back() > d.t.front())) throw InputError(path, "has fewer than two samples in time");
  const double t0 = d.t.front(), scale = duration / (d.t.back() - t0);
  for (double& t : d.t) t = (t - t0) * scale;
}

}  // namespace

sim::DemoOverlay load_demo_overlay(const std::string& path, double trajectory_duration) {
  sim::DemoOverlay d;
  if (path.ends_with(".csv")) {
    const Demonstration demo = parse_trajectory_csv(read_file(path));
    d.t = demo.t;
    d.position = demo.position;
    d.orientation = demo.orientation;
    d.grip = demo.grip;
  } else {
    const Json j = read_json_file(path, path);
    if (j.is_object() && j.value("kind", "") == "hand_track") {
      const HandTrack track = hand_track_from_json(j);
      const double gap = std::numeric_limits<double>::quiet_NaN();  // a break in the lines
      for (const HandSample& s : track.samples) {
        const bool seen = s.valid || s.interpolated;
        d.t.push_back(s.t);
        d.position.push_back(seen ? s.wrist : Vec3::Constant(gap));
        d.orientation.push_back(seen ? s.gripper : Quat(gap, gap, gap, gap));
        d.grip.push_back(seen ? (s.grasp ? 1.0 : 0.0) : gap);
        d.thumb_index.push_back(seen ? s.thumb_index : gap);
      }
    } else {
      const Demonstration demo = demonstration_from_json(j);
      d.t = demo.t;
      d.position = demo.position;
      d.orientation = demo.orientation;
      d.grip = demo.grip;
    }
  }
  scale_time(d, trajectory_duration, path);
  return d;
}

}  // namespace mimic::cli
