#include "learn/features/learn_from.hpp"

#include <string>

#include "core/error.hpp"
#include "learn/features/demonstration_from.hpp"
#include "learn/dmp/learn_skill.hpp"

namespace mimic {
namespace {

// Fit to `fitted`; quality against `given`, and against `fitted` too when they differ.
Skill learn_measured(const Demonstration& given, const Demonstration& fitted, const LearnParams& used, bool smoothed) {
  Skill skill = learn_skill(fitted, used);
  if (smoothed) {
    skill.quality.filtered_rmse = skill.quality.reproduction_rmse;
    skill.quality.filtered_max = skill.quality.reproduction_max;
    const SkillQuality as_given = measure_reproduction(skill, given);
    skill.quality.reproduction_rmse = as_given.reproduction_rmse;
    skill.quality.reproduction_max = as_given.reproduction_max;
    skill.quality.orientation_rmse_deg = as_given.orientation_rmse_deg;
  }
  return skill;
}

}  // namespace

Skill learn_from_trajectory(const Demonstration& given, const LearnParams& params) {
  LearnParams used = params;
  used.filter_window = params.trajectory_filter_window();
  const bool smoothed = *used.filter_window > 1;
  return learn_measured(given, smoothed ? smooth_demonstration(given, *used.filter_window) : given, used, smoothed);
}

Skill learn_from_track(const HandTrack& track, const LearnParams& params) {
  // A track smoothed at extraction cannot be smoothed otherwise: only an explicit other window is
  // refused (unset, or the same, learns it as it is).
  if (track.filter_window > 1 && params.filter_window && *params.filter_window != track.filter_window)
    throw InputError("filter_window", "the track was smoothed at extraction with filter_window=" +
                                          std::to_string(track.filter_window) + "; extract it raw (filter_window 1) to learn with " +
                                          std::to_string(*params.filter_window) + ", or leave filter_window unset");
  LearnParams used = params;
  used.orientation_feature = track.orientation_feature;
  const int k = params.track_filter_window(frame_period(track));
  const bool smoothed = track.filter_window <= 1 && k > 1;
  used.filter_window = smoothed ? k : track.filter_window;
  const Demonstration fitted = demonstration_from_track(track, params);
  if (!smoothed) return learn_measured(fitted, fitted, used, false);
  // The input as given is the track built again without the filter, not `fitted` unsmoothed: a
  // track is smoothed as a track (the paper feature's angles filtered as angles).
  LearnParams raw = params;
  raw.filter_window = 1;
  return learn_measured(demonstration_from_track(track, raw), fitted, used, true);
}

}  // namespace mimic
