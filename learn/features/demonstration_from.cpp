#include "learn/features/demonstration_from.hpp"

#include <algorithm>
#include <vector>

#include "core/error.hpp"
#include "learn/features/grasp_schedule.hpp"
#include "learn/features/track/mean_filter.hpp"

namespace mimic {

namespace {

// The grasp measure a track is learned with: its own, unless the params ask for another it
// carries. A closure track carries the thumb-index distance in the metric hand too, so a fixed
// grasp_threshold (a number of metres: the paper's rule on that distance) reads it; a shape track
// whose samples all have their opening can be read by closure. Anything else needs the recording
// extracted again, and is refused rather than read in the wrong unit.
GraspMeasure measure_to_learn(const HandTrack& track, const LearnParams& p) {
  const GraspMeasure own = track.grasp_measure;
  if (!p.grasp_measure) return p.grasp_threshold && own == GraspMeasure::closure ? GraspMeasure::shape : own;
  const GraspMeasure asked = *p.grasp_measure;
  if (asked == own) return own;
  const bool opening = std::all_of(track.samples.begin(), track.samples.end(),
                                   [](const HandSample& s) { return !s.valid || s.hand_opening.has_value(); });
  if ((asked == GraspMeasure::shape && own == GraspMeasure::closure) || (asked == GraspMeasure::closure && opening))
    return asked;
  throw InputError("grasp_measure", std::string("the track was extracted with grasp_measure=") + to_string(own) +
                                        " and does not carry " + to_string(asked) +
                                        "; extract it again, or leave grasp_measure unset to learn with the track's");
}

}  // namespace

HandTrack track_as_learned(HandTrack track, const LearnParams& params, GapReport* gaps) {
  // The track says how its orientation was computed; only an explicit other choice is refused.
  if (params.orientation_feature && track.orientation_feature != *params.orientation_feature)
    throw InputError("orientation_feature", std::string("the track was extracted with orientation_feature=") +
                                                to_string(track.orientation_feature) +
                                                "; extract it again to learn with " +
                                                to_string(*params.orientation_feature) +
                                                ", or leave orientation_feature unset to learn with the track's");
  const GapReport report = fill_gaps(track, params.max_gap);
  if (gaps) *gaps = report;
  // The grasp schedule runs before smoothing (which leaves the flags alone): averaging the
  // distance across a pinch would move the transition by about a seventh of the window. Its
  // dwell time keeps a frame the landmarker gets wrong (a pinch seen open) from opening the
  // gripper mid-carry.
  track.grasp_measure = measure_to_learn(track, params);
  apply_grasp_schedule(track, GraspOptions::from(params));
  if (const int k = params.track_filter_window(frame_period(track)); track.filter_window <= 1 && k > 1)
    track = smooth_track(track, k);
  return track;
}

Demonstration demonstration_from_track(HandTrack track, const LearnParams& params, GapReport* gaps) {
  const HandTrack learned = track_as_learned(std::move(track), params, gaps);
  Demonstration demo;
  for (const HandSample& s : learned.samples) {
    demo.t.push_back(s.t);
    demo.position.push_back(s.wrist);
    demo.orientation.push_back(s.gripper().normalized());
    demo.grip.push_back(s.grasp ? 1.0 : 0.0);
  }
  return demo;
}

Demonstration smooth_demonstration(const Demonstration& demo, int k) {
  if (k <= 1) return demo;
  Demonstration out = demo;
  const std::size_t n = demo.size();
  std::vector<double> in(n), filtered(n);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t i = 0; i < n; ++i) in[i] = demo.position[i][a];
    mean_filter(in, filtered, k);
    for (std::size_t i = 0; i < n; ++i) out.position[i][a] = filtered[i];
  }
  mean_filter_quaternions(demo.orientation, out.orientation, k);
  return out;
}

}  // namespace mimic
