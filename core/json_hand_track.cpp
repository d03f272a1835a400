#include "core/json_codec.hpp"
#include "core/json_reader.hpp"

namespace mimic {
using namespace json_detail;

inline constexpr int kHandTrackSchemaVersion = 1;

Json to_json(const HandTrack& track) {
  Json samples = Json::array();
  for (const HandSample& s : track.samples) {
    if (!s.valid && !s.interpolated) {  // a gap: nothing was observed
      samples.push_back({{"t", s.t}, {"valid", false}, {"interpolated", false}});
      continue;
    }
    samples.push_back({
        {"t", s.t},
        {"wrist", vec3_json(s.wrist)},
        {"hand", quat_json(s.hand)},
        {"gripper", quat_json(s.gripper)},
        {"euler", {{"yaw", s.euler.yaw}, {"pitch", s.euler.pitch}, {"roll", s.euler.roll}}},
        {"thumb_index", s.thumb_index},
        {"grasp", s.grasp},
        {"valid", s.valid},
        {"interpolated", s.interpolated},
    });
  }
  return {{"kind", "hand_track"},
          {"schema_version", kHandTrackSchemaVersion},
          {"orientation_feature", track.orientation_feature},
          {"grasp_threshold", track.grasp_threshold},
          {"filter_window", track.filter_window},
          {"samples", samples}};
}

HandTrack hand_track_from_json(const Json& j) {
  check_header(j, "hand_track", kHandTrackSchemaVersion);
  HandTrack track;
  track.orientation_feature = string(member(j, "orientation_feature", ""), "orientation_feature");
  parse_orientation_feature(track.orientation_feature);
  track.grasp_threshold = number(member(j, "grasp_threshold", ""), "grasp_threshold");
  track.filter_window = integer(member(j, "filter_window", ""), "filter_window");
  if (track.filter_window < 1) throw InputError("filter_window", "must be at least 1");
  const Json& samples = array(member(j, "samples", ""), "samples");
  track.samples.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::string p = index("samples", i);
    const Json& js = samples[i];
    HandSample s;
    s.t = number(member(js, "t", p), join(p, "t"));
    s.valid = boolean(member(js, "valid", p), join(p, "valid"));
    if (auto it = js.find("interpolated"); it != js.end())
      s.interpolated = boolean(*it, join(p, "interpolated"));
    if (s.valid || s.interpolated) {
      s.wrist = vec3(member(js, "wrist", p), join(p, "wrist"));
      s.hand = quat_wxyz(member(js, "hand", p), join(p, "hand"));
      s.gripper = quat_wxyz(member(js, "gripper", p), join(p, "gripper"));
      const Json& e = member(js, "euler", p);
      const std::string ep = join(p, "euler");
      s.euler = {number(member(e, "yaw", ep), join(ep, "yaw")),
                 number(member(e, "pitch", ep), join(ep, "pitch")),
                 number(member(e, "roll", ep), join(ep, "roll"))};
      s.thumb_index = number(member(js, "thumb_index", p), join(p, "thumb_index"));
      s.grasp = boolean(member(js, "grasp", p), join(p, "grasp"));
    }
    if (!track.samples.empty() && s.t <= track.samples.back().t)
      throw InputError(join(p, "t"), "time must increase from sample to sample");
    track.samples.push_back(s);
  }
  return track;
}

}  // namespace mimic
