#pragma once
// What a trajectory request asks of a version learned from several demos (docs/promp.md, docs/api.md):
// spread=1, the per-sample standard deviations of position and orientation beside the samples (JSON
// members position_std and orientation_std; CSV columns); via=t,x,y,z[,sigma][;...], the most likely
// trajectory of the distribution through those points. A version learned from one demo has no
// distribution: either is a 422 naming the parameter.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/csv/trajectory_writer.hpp"
#include "learn/promp/promp.hpp"
#include "learn/promp/served_spread.hpp"
#include "learn/promp/via_points.hpp"
#include "server/app/app.hpp"
#include "server/http/query.hpp"
#include "server/routes/trajectory_query.hpp"

namespace mimic::server {

inline constexpr std::size_t kMaxViaPoints = 20;

struct DistributionRequest {
  bool spread = false;
  std::vector<ViaPoint> via;
  bool any() const { return spread || !via.empty(); }
};

// 400 naming spread or via for what does not parse.
DistributionRequest distribution_request(const QueryReader& q);

// The version's distribution around its mean skill (`digest`: the version's, as resolved), read and
// parsed once and then kept (server/data/version_memo.hpp; MIMIC_DISTRIBUTION_MEMO=0 parses every
// request afresh, as bench/trajectory_load.sh compares); a 422 naming `field` for a one-demo version.
std::shared_ptr<const Promp> version_distribution(App& app, const std::string& library, const std::string& skill,
                                                  std::int64_t version, const std::string& digest, const Skill& mean,
                                                  const std::string& field);
// After this instance deleted a library (skill: nullopt) or a skill: the distributions kept of it go.
void forget_distributions(const std::string& library, const std::optional<std::string>& skill);

// What spread and via make of a prepared trajectory, as the HTTP route and the gRPC face both serve
// it: with via-points, the conditioned skill in place of the version's (its digest marked with
// `via_text`, the points as asked), and for a spread the distribution it is drawn from (the
// conditioned one with via-points: its band is the posterior's). Nothing asked: nothing changed.
struct ServedDistribution {
  std::shared_ptr<const Promp> promp;
  std::optional<ConditionedDistribution> given;  // with via-points
};
ServedDistribution apply_distribution(App& app, const std::string& library, const std::string& skill,
                                      PreparedTrajectory& prepared, const DistributionRequest& asked,
                                      const std::string& via_text);
// Each served sample's spread (after any time scaling: the phase of a sample is its t over the
// served duration).
std::vector<SampleSpread> spread_of(const ServedDistribution& d, const PreparedTrajectory& prepared,
                                    const plan::PlannedTrajectory& planned);

// ,"position_std":[[...],...],"orientation_std":[[...],...] (JSON members, appended).
void append_spread_members(std::string& members, const std::vector<SampleSpread>& spread, NumberFormat f);
// Six columns more on every line of a trajectory CSV (the header's names, then each sample's values).
std::string with_spread_columns(const std::string& csv, const std::vector<SampleSpread>& spread, NumberFormat f);

}  // namespace mimic::server
