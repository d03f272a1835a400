#include "client/commands/offline/learn_together.hpp"

#include "client/files.hpp"
#include "core/csv/demonstration_csv.hpp"
#include "core/error.hpp"
#include "learn/features/prepared_demonstration.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/promp_json.hpp"

namespace mimic::cli {
namespace {

// One input as `mimic learn` would fit it (learn/features/prepared_demonstration.hpp).
PreparedDemonstration prepare(const std::string& path, const LearnParams& params) {
  LearningInput in = read_learning_input(path);
  if (auto* track = std::get_if<HandTrack>(&in)) return prepare_track(std::move(*track), params);
  return prepare_trajectory(std::get<Demonstration>(std::move(in)), params);
}

}  // namespace

LearningInput read_learning_input(const std::string& path) {
  const std::string content = read_file(path);
  if (!path.ends_with(".json")) return demonstration_from_csv(content);
  Json j;
  try {
    j = Json::parse(content);
  } catch (const Json::parse_error& e) {
    throw InputError(path, std::string("is not valid JSON: ") + e.what());
  }
  return hand_track_from_json(j);
}

Together learn_together(const std::vector<std::string>& files, const LearnParams& params, bool exclude_outliers) {
  std::vector<Demonstration> demos;
  LearnParams used = params;
  for (std::size_t i = 0; i < files.size(); ++i) {
    PreparedDemonstration p = prepare(files[i], params);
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
