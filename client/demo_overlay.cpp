#include "client/demo_overlay.hpp"

#include "client/files.hpp"
#include "core/json/json_codec.hpp"
#include "core/csv/demonstration_csv.hpp"

namespace mimic::cli {

DemoOverlay load_demo_overlay(const std::string& path, double trajectory_duration) {
  DemoOverlay d;
  if (path.ends_with(".csv")) {
    d = demo_overlay(demonstration_from_csv(read_file(path)));
  } else {
    const Json j = read_json_file(path, path);
    d = j.is_object() && j.value("kind", "") == "hand_track" ? demo_overlay(hand_track_from_json(j))
                                                              : demo_overlay(demonstration_from_json(j));
  }
  fit_to_duration(d, trajectory_duration, path);
  return d;
}

}  // namespace mimic::cli
