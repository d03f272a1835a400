#include "client/commands/learn_together.hpp"

#include "client/files.hpp"
#include "core/demonstration_csv.hpp"
#include "core/error.hpp"
#include "learn/features/demonstration_from.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"

namespace mimic::cli {
namespace {

struct Prepared {
  Demonstration demo;
  LearnParams used;
};

// One input as `mimic learn` would fit it (learn/features/learn_from.cpp): the same filter window
// and orientation feature, recorded in the params used.
Prepared prepare(const std::string& path, const LearnParams& params) {
  const std::string content = read_file(path);
  Prepared p{{}, params};
  if (path.ends_with(".json")) {
    Json j;
    try {
      j = Json::parse(content);
    } catch (const Json::parse_error& e) {
      throw InputError(path, std::string("is not valid JSON: ") + e.what());
    }
    const HandTrack track = hand_track_from_json(j);
    if (track.filter_window > 1 && params.filter_window && *params.filter_window != track.filter_window)
      throw InputError("filter_window", path + " was smoothed at extraction with filter_window=" +
                                            std::to_string(track.filter_window) + "; leave filter_window unset");
    p.used.orientation_feature = track.orientation_feature;
    const int k = params.track_filter_window(frame_period(track));
    p.used.filter_window = track.filter_window <= 1 && k > 1 ? k : track.filter_window;
    p.demo = demonstration_from_track(track, params);
    return p;
  }
  const Demonstration given = demonstration_from_csv(content);
  p.used.filter_window = params.trajectory_filter_window();
  p.demo = *p.used.filter_window > 1 ? smooth_demonstration(given, *p.used.filter_window) : given;
  return p;
}

}  // namespace

Together learn_together(const std::vector<std::string>& files, const LearnParams& params, bool exclude_outliers) {
  std::vector<Demonstration> demos;
  LearnParams used = params;
  for (std::size_t i = 0; i < files.size(); ++i) {
    Prepared p = prepare(files[i], params);
    if (i == 0) used = p.used;
    demos.push_back(std::move(p.demo));
  }
  PrompOptions options;
  options.exclude_outliers = exclude_outliers;
  const Promp promp = learn_promp(demos, used, options);
  Together out{promp.mean, {{"quality", to_json(promp.quality)}, {"grasp", to_json(promp.grasp)}, {"inputs", files}}};
  return out;
}

}  // namespace mimic::cli
