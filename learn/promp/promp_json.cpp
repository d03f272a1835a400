#include "learn/promp/promp_json.hpp"

namespace mimic {
namespace {

Json spread(const SpreadAt& s) { return {{"position", s.position}, {"orientation", s.orientation}}; }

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

}  // namespace mimic
