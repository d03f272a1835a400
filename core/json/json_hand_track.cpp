#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

#include <numbers>

namespace mimic {
using namespace json_detail;

// 2: the 21 3D landmarks, landmarks_agreed, hand_scale and gap reasons per sample; the grasp
// measure and both thresholds per track. Version 1 documents still read.
inline constexpr int kHandTrackSchemaVersion = 2;

// A sample's orientation is one fact, `hand`. `gripper` and `euler` are written for readers; an
// uploaded track may leave `gripper` out, and `euler` too in a palm track (both are derived; a
// paper track's angles are its feature). Given, they must be the hand's (docs/conventions.md).
namespace {
constexpr double kOrientationAgreement = 1e-3;  // radians (0.06 deg: a few printed digits)

void check_agrees(const Quat& derived, const Quat& given, const std::string& field) {
  const double off = angular_distance(derived, given);
  if (off > kOrientationAgreement)
    throw InputError(field, "disagrees with the sample's hand by " + std::to_string(off * 180 / std::numbers::pi) +
                                " deg (it is derived from hand: leave it out or send the hand's)");
}
}  // namespace

Json to_json(const HandTrack& track) {
  Json samples = Json::array();
  for (const HandSample& s : track.samples) {
    if (!s.valid && !s.interpolated) {  // a gap: nothing was observed
      samples.push_back({{"t", s.t}, {"valid", false}, {"interpolated", false}, {"gap", to_string(s.gap)}});
      continue;
    }
    Json js = {
        {"t", s.t},
        {"wrist", vec3_json(s.wrist)},
        {"hand", quat_json(s.hand)},
        {"gripper", quat_json(s.gripper())},
        {"euler", {{"yaw", s.euler.yaw}, {"pitch", s.euler.pitch}, {"roll", s.euler.roll}}},
        {"thumb_index", s.thumb_index},
        {"grasp", s.grasp},
        {"valid", s.valid},
        {"interpolated", s.interpolated},
    };
    if (s.interpolated) js["gap"] = to_string(s.gap);
    if (s.orientation_interpolated) js["orientation_interpolated"] = true;
    if (s.hand_opening) js["hand_opening"] = *s.hand_opening;
    if (s.landmarks) {
      Json points = Json::array();
      for (const Vec3& p : *s.landmarks) points.push_back(vec3_json(p));
      js["landmarks"] = std::move(points);
      js["landmarks_agreed"] = s.landmarks_agreed;
      js["hand_scale"] = s.hand_scale;
    }
    samples.push_back(std::move(js));
  }
  return {{"kind", "hand_track"},
          {"schema_version", kHandTrackSchemaVersion},
          {"orientation_feature", to_string(track.orientation_feature)},
          {"grasp_measure", to_string(track.grasp_measure)},
          {"grasp_threshold", track.grasp_threshold_auto ? Json("auto") : Json(track.grasp_threshold)},
          {"grasp_close_below", track.grasp_threshold},
          {"grasp_open_above", track.grasp_release_threshold},
          {"filter_window", track.filter_window},
          {"samples", samples}};
}

HandTrack hand_track_from_json(const Json& j) {
  check_header(j, "hand_track", kHandTrackSchemaVersion);
  HandTrack track;
  track.orientation_feature = parse_orientation_feature(string(member(j, "orientation_feature", ""), "orientation_feature"));
  if (const auto it = j.find("grasp_measure"); it != j.end())
    track.grasp_measure = parse_grasp_measure(string(*it, "grasp_measure"));
  const Json& threshold = member(j, "grasp_threshold", "");
  track.grasp_threshold_auto = threshold.is_string() && threshold.get<std::string>() == "auto";
  if (track.grasp_threshold_auto) {
    track.grasp_threshold = number(member(j, "grasp_close_below", ""), "grasp_close_below");
  } else {
    track.grasp_threshold = number(threshold, "grasp_threshold");
  }
  track.grasp_release_threshold = track.grasp_threshold;
  if (const auto it = j.find("grasp_open_above"); it != j.end()) track.grasp_release_threshold = number(*it, "grasp_open_above");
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
    if (auto it = js.find("gap"); it != js.end()) s.gap = parse_gap_reason(string(*it, join(p, "gap")), join(p, "gap"));
    if (auto it = js.find("orientation_interpolated"); it != js.end())
      s.orientation_interpolated = boolean(*it, join(p, "orientation_interpolated"));
    if (s.valid || s.interpolated) {
      s.wrist = vec3(member(js, "wrist", p), join(p, "wrist"));
      s.hand = quat_wxyz(member(js, "hand", p), join(p, "hand"));
      // Samples filled in across a gap by Mimic before it kept the two in agreement (stored
      // demos) are made to agree, not refused: a paper track's hand is read from its angles.
      const bool check = s.valid;
      if (auto it = js.find("gripper"); it != js.end() && check)
        check_agrees(s.gripper(), quat_wxyz(*it, join(p, "gripper")), join(p, "gripper"));
      if (auto it = js.find("euler"); it != js.end()) {
        const std::string ep = join(p, "euler");
        s.euler = {number(member(*it, "yaw", ep), join(ep, "yaw")),
                   number(member(*it, "pitch", ep), join(ep, "pitch")),
                   number(member(*it, "roll", ep), join(ep, "roll"))};
        if (check) check_agrees(s.hand, quat_from_euler(s.euler), ep);
        else if (track.orientation_feature == OrientationFeature::paper) s.hand = quat_from_euler(s.euler);
        else s.euler = euler_near(s.hand, s.euler);
      } else if (track.orientation_feature == OrientationFeature::paper) {
        // The paper's feature is its angles (eq. 6, pitch over the full circle): not derivable
        // from the quaternion without choosing a branch, so a paper track must give them.
        throw InputError(join(p, "euler"), "is required in a track with orientation_feature paper (its angles are the feature)");
      } else {
        s.euler = euler_from_quat(s.hand);
      }
      s.thumb_index = number(member(js, "thumb_index", p), join(p, "thumb_index"));
      if (auto it = js.find("hand_opening"); it != js.end()) s.hand_opening = number(*it, join(p, "hand_opening"));
      else if (track.grasp_measure == GraspMeasure::closure)
        throw InputError(join(p, "hand_opening"), "is required in a track whose grasp_measure is closure (it is the measure)");
      s.grasp = boolean(member(js, "grasp", p), join(p, "grasp"));
      if (auto it = js.find("landmarks"); it != js.end()) {
        const std::string lp = join(p, "landmarks");
        const Json& points = array(*it, lp);
        if (points.size() != 21) throw InputError(lp, "must hold 21 points");
        s.landmarks.emplace();
        for (std::size_t k = 0; k < 21; ++k) (*s.landmarks)[k] = vec3(points[k], index(lp, k));
        s.landmarks_agreed = integer(member(js, "landmarks_agreed", p), join(p, "landmarks_agreed"));
        s.hand_scale = number(member(js, "hand_scale", p), join(p, "hand_scale"));
      }
    }
    if (!track.samples.empty() && s.t <= track.samples.back().t)
      throw InputError(join(p, "t"), "time must increase from sample to sample");
    track.samples.push_back(s);
  }
  unwrap_euler(track);  // as given or derived, the angles are continuous along the track
  return track;
}

}  // namespace mimic
