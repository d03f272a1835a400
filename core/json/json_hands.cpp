#include "core/json/json_codec.hpp"
#include "core/json/json_reader.hpp"

namespace mimic {
using namespace json_detail;

inline constexpr int kHandsSchemaVersion = 1;

namespace {
Json points(const std::array<Eigen::Vector3d, kHandLandmarks>& p) {
  Json out = Json::array();
  for (const auto& v : p) out.push_back(vec3_json(v));
  return out;
}
}  // namespace

Json to_json(const HandLandmarks& h) {
  // The oracle's field names (handedness, landmarks, world_landmarks) plus what it leaves implicit.
  return {{"handedness", {{"label", h.label}, {"score", h.label_score}, {"index", h.label_index}}},
          {"hand", h.anatomical},
          {"presence", h.presence},
          {"roi",
           {{"x_center", h.roi.x_center},
            {"y_center", h.roi.y_center},
            {"width", h.roi.width},
            {"height", h.roi.height},
            {"rotation", h.roi.rotation}}},
          {"landmarks", points(h.image)},
          {"world_landmarks", points(h.world)}};
}

Json to_json(const HandsResult& r) {
  Json hands = Json::array();
  for (const auto& h : r.hands) hands.push_back(to_json(h));
  return {{"kind", "hands"},
          {"schema_version", kHandsSchemaVersion},
          {"width", r.width},
          {"height", r.height},
          {"num_hands", r.hands.size()},
          {"palm_detector_ran", r.palm_detector_ran},
          {"hands", hands}};
}

}  // namespace mimic
