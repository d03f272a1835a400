#include "learn/features/prepared_demonstration.hpp"

#include <string>

#include "core/error.hpp"
#include "learn/features/demonstration_from.hpp"

namespace mimic {

PreparedDemonstration prepare_track(const HandTrack& track, const LearnParams& params) {
  if (track.filter_window > 1 && params.filter_window && *params.filter_window != track.filter_window)
    throw InputError("filter_window", "a track was smoothed at extraction with filter_window=" +
                                          std::to_string(track.filter_window) + "; leave filter_window unset");
  PreparedDemonstration p{{}, params};
  p.used.orientation_feature = track.orientation_feature;
  const int k = params.track_filter_window(frame_period(track));
  p.used.filter_window = track.filter_window <= 1 && k > 1 ? k : track.filter_window;
  p.demo = demonstration_from_track(track, params);
  return p;
}

PreparedDemonstration prepare_trajectory(const Demonstration& given, const LearnParams& params) {
  PreparedDemonstration p{{}, params};
  p.used.filter_window = params.trajectory_filter_window();
  p.demo = *p.used.filter_window > 1 ? smooth_demonstration(given, *p.used.filter_window) : given;
  return p;
}

PreparedDemonstration prepare_content(std::string_view kind, const Json& content, const LearnParams& params) {
  return kind == "hand_track" ? prepare_track(hand_track_from_json(content), params)
                              : prepare_trajectory(demonstration_from_json(content), params);
}

}  // namespace mimic
