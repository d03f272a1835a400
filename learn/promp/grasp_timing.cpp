#include "learn/promp/grasp_timing.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mimic {
namespace {

struct Changes {
  double initial = 0;
  std::vector<GraspChange> list;  // t on the demo's own clock, from its first sample
};

Changes changes_of(const Demonstration& d) {
  auto closed = [&](std::size_t i) { return d.grip[i] >= 0.5 ? 1.0 : 0.0; };
  Changes c;
  c.initial = closed(0);
  for (std::size_t i = 1; i < d.size(); ++i)
    if (closed(i) != closed(i - 1))
      c.list.push_back({0.5 * (d.t[i - 1] + d.t[i]) - d.t.front(), closed(i), 0});
  return c;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

GraspTiming grasp_timing(const std::vector<Demonstration>& demos, const AlignedDemos& aligned) {
  std::vector<Changes> all;
  for (const Demonstration& d : demos) all.push_back(changes_of(d));
  // The schedule most share; on a tie, the reference's (then the first).
  std::map<std::pair<double, std::size_t>, std::size_t> votes;
  for (const Changes& c : all) ++votes[{c.initial, c.list.size()}];
  std::pair<double, std::size_t> key{all[aligned.reference].initial, all[aligned.reference].list.size()};
  for (const auto& [k, count] : votes)
    if (count > votes[key]) key = k;
  GraspTiming out;
  out.initial = key.first;
  std::vector<std::vector<double>> times(key.second);
  for (std::size_t d = 0; d < all.size(); ++d) {
    if (all[d].initial != key.first || all[d].list.size() != key.second) {
      out.differing.push_back(d);
      continue;
    }
    for (std::size_t k = 0; k < key.second; ++k) times[k].push_back(common_time(aligned, d, all[d].list[k].t));
  }
  double value = key.first;
  for (const auto& ts : times) {
    value = 1 - value;
    double spread = 0;
    if (ts.size() > 1) {
      double mean = 0;
      for (double t : ts) mean += t;
      mean /= static_cast<double>(ts.size());
      for (double t : ts) spread += (t - mean) * (t - mean);
      spread = std::sqrt(spread / static_cast<double>(ts.size() - 1));
    }
    out.changes.push_back({median(ts), value, spread});
  }
  return out;
}

}  // namespace mimic
