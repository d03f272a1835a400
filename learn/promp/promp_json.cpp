#include "learn/promp/promp_json.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "learn/promp/aligned_set_json.hpp"

namespace mimic {
namespace {

Json spread(const SpreadAt& s) { return {{"position", s.position}, {"orientation", s.orientation}}; }

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

Json to_json(const PrompQuality& q) {
  Json demos = Json::array();
  for (std::size_t i = 0; i < q.per_demo.size(); ++i) {
    const DemoQuality& d = q.per_demo[i];
    Json row = {{"index", i},
                {"duration", d.duration},
                {"alignment_cost", d.alignment_cost},
                {"outlier_distance", d.outlier_distance},
                {"outlier", d.outlier},
                {"used", d.used},
                {"loo_rmse", d.loo_rmse},
                {"grasp_differs", d.grasp_differs}};
    if (d.outlier)
      row["reason"] = "its aligned path is " + std::to_string(d.outlier_distance).substr(0, 4) +
                      " of the others' spreads from their mean (more than 3)";
    demos.push_back(std::move(row));
  }
  return {{"demos", q.demos},
          {"used", q.used},
          {"reference", q.reference},
          {"alignment_cost", q.alignment_cost},
          {"spread", {{"start", spread(q.start)}, {"middle", spread(q.middle)}, {"end", spread(q.end)}}},
          {"loo_rmse", q.loo_rmse},
          {"loo_max", q.loo_max},
          {"per_demo", demos}};
}

Json to_json(const GraspTiming& g) {
  Json changes = Json::array();
  for (const GraspChange& c : g.changes) changes.push_back({{"t", c.t}, {"value", c.value}, {"spread", c.spread}});
  return {{"initial", g.initial}, {"changes", changes}, {"differing", g.differing}};
}

Json distribution_json(const Promp& p) {
  Json samples = Json::array();
  for (const Eigen::VectorXd& s : p.weights.samples) samples.push_back(std::vector<double>(s.data(), s.data() + s.size()));
  Json orientation = Json::array();
  for (const Vec3& v : p.orientation_std) orientation.push_back({v.x(), v.y(), v.z()});
  Json out = {{"samples", samples}, {"profile_u", p.profile_u}, {"orientation_std", orientation},
              {"grasp", to_json(p.grasp)},  {"used", p.used}, {"quality", to_json(p.quality)}};
  if (!p.aligned.empty()) out["aligned"] = to_json(p.aligned);
  return out;
}

Promp promp_from_json(const Json& j, Skill mean) {
  Promp p;
  try {
    std::vector<Eigen::VectorXd> samples;
    const auto dim = static_cast<std::size_t>(6 + 3 * mean.position_weights.cols());
    for (const Json& s : j.at("samples")) {
      const auto v = s.get<std::vector<double>>();
      if (v.size() != dim) throw InputError("distribution", "a sample has " + std::to_string(v.size()) + " parameters, not " + std::to_string(dim));
      if (!all_finite(v)) throw InputError("distribution", "a sample has a parameter that is not finite");
      samples.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    }
    if (samples.size() < 2) throw InputError("distribution", "fewer than 2 samples");
    p.weights = WeightDistribution::of(std::move(samples));
    p.profile_u = j.at("profile_u").get<std::vector<double>>();
    if (!all_finite(p.profile_u)) throw InputError("distribution", "profile_u has a value that is not finite");
    for (const Json& v : j.at("orientation_std")) {
      const Vec3 s(v.at(0), v.at(1), v.at(2));
      if (!s.allFinite() || (s.array() < 0).any())
        throw InputError("distribution", "orientation_std has a value that is not finite or is negative");
      p.orientation_std.push_back(s);
    }
    if (p.profile_u.size() != p.orientation_std.size() || p.profile_u.size() < 2)
      throw InputError("distribution", "profile_u and orientation_std differ in length");
    // Read back by phase (served_spread's interpolation): strictly increasing, as learning writes it
    // (an imported document is held to it).
    for (std::size_t k = 1; k < p.profile_u.size(); ++k)
      if (!(p.profile_u[k] > p.profile_u[k - 1])) throw InputError("distribution", "profile_u is not strictly increasing");
    // Input indices learned from, one per sample, increasing, among the inputs (aligned's demos).
    const Json& used = j.at("used");
    for (const Json& u : used)
      if (!u.is_number_integer() || u.get<std::int64_t>() < 0) throw InputError("distribution", "used has an entry that is not an input index");
    p.used = used.get<std::vector<std::size_t>>();
    if (p.used.size() != p.weights.samples.size())
      throw InputError("distribution", "used names " + std::to_string(p.used.size()) + " demos, not one per sample (" +
                                           std::to_string(p.weights.samples.size()) + ")");
    for (std::size_t k = 1; k < p.used.size(); ++k)
      if (!(p.used[k] > p.used[k - 1])) throw InputError("distribution", "used is not strictly increasing");
    if (j.contains("aligned")) {
      p.aligned = aligned_set_from_json(j["aligned"]);
      if (p.used.back() >= p.aligned.position.size())
        throw InputError("distribution", "used names an input past aligned's " + std::to_string(p.aligned.position.size()) + " demos");
    }
  } catch (const Json::exception& e) {
    throw InputError("distribution", std::string("is not a distribution document: ") + e.what());
  }
  p.mean = std::move(mean);
  return p;
}

}  // namespace mimic
