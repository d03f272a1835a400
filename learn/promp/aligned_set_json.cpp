#include "learn/promp/aligned_set_json.hpp"

#include <cmath>

#include "core/error.hpp"

namespace mimic {
namespace {

[[noreturn]] void bad(const std::string& what) { throw InputError("distribution", "aligned" + what); }

double finite(const Json& v, const std::string& where) {
  if (!v.is_number()) bad(where + " is not a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) bad(where + " is not finite");
  return x;
}

const Json& array(const Json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_array()) bad(where + "." + key + " is not an array");
  return j[key];
}

bool flag(const Json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_boolean()) bad(where + "." + key + " is not a boolean");
  return j[key].get<bool>();
}

}  // namespace

Json to_json(const AlignedSet& set) {
  Json demos = Json::array();
  for (std::size_t d = 0; d < set.position.size(); ++d) {
    Json position = Json::array();
    for (const Vec3& p : set.position[d]) position.push_back({p.x(), p.y(), p.z()});
    demos.push_back({{"position", std::move(position)},
                     {"grip", set.grip[d]},
                     {"alignment_cost", set.cost[d]},
                     {"used", bool(set.used[d])},
                     {"outlier", bool(set.outlier[d])}});
  }
  return {{"reference", set.reference}, {"t", set.t}, {"demos", std::move(demos)}};
}

AlignedSet aligned_set_from_json(const Json& j) {
  AlignedSet out;
  if (!j.is_object()) bad(" is not an object");
  for (const Json& v : array(j, "t", "")) out.t.push_back(finite(v, ".t[]"));
  if (out.t.size() < 2) bad(".t has fewer than 2 samples");
  if (out.t.front() != 0) bad(".t does not start at 0");
  for (std::size_t k = 1; k < out.t.size(); ++k)
    if (!(out.t[k] > out.t[k - 1])) bad(".t is not strictly increasing");
  const Json& demos = array(j, "demos", "");
  if (demos.size() < 2) bad(".demos has fewer than 2 demos");
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::string at = ".demos[" + std::to_string(d) + "]";
    const Json& position = array(demos[d], "position", at);
    const Json& grip = array(demos[d], "grip", at);
    if (position.size() != out.t.size() || grip.size() != out.t.size())
      bad(at + ": position and grip must have one entry per sample of t (" + std::to_string(out.t.size()) + ")");
    std::vector<Vec3> p;
    for (const Json& x : position) {
      if (!x.is_array() || x.size() != 3) bad(at + ".position[] is not [x, y, z]");
      p.emplace_back(finite(x[0], at + ".position[]"), finite(x[1], at + ".position[]"), finite(x[2], at + ".position[]"));
    }
    std::vector<double> g;
    for (const Json& x : grip) g.push_back(finite(x, at + ".grip[]"));
    if (!demos[d].contains("alignment_cost")) bad(at + ".alignment_cost is missing");
    const double cost = finite(demos[d]["alignment_cost"], at + ".alignment_cost");
    if (cost < 0) bad(at + ".alignment_cost is negative");
    out.position.push_back(std::move(p));
    out.grip.push_back(std::move(g));
    out.cost.push_back(cost);
    out.used.push_back(flag(demos[d], "used", at));
    out.outlier.push_back(flag(demos[d], "outlier", at));
  }
  if (!j.contains("reference") || !j["reference"].is_number_integer() || j["reference"].get<std::int64_t>() < 0 ||
      j["reference"].get<std::size_t>() >= demos.size())
    bad(".reference is not the index of one of its demos");
  out.reference = j["reference"].get<std::size_t>();
  return out;
}

}  // namespace mimic
