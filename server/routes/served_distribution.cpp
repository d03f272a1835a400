#include "server/routes/served_distribution.hpp"

#include <cstdlib>
#include <sstream>

#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "core/json/json_text.hpp"
#include "learn/promp/promp_json.hpp"
#include "server/data/version_memo.hpp"

namespace mimic::server {
namespace {

ApiError bad(const std::string& field, const std::string& message) {
  return ApiError(http::status::bad_request, "invalid_parameter", message, field);
}

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t comma = text.find(',', at);
    const auto v = parse_finite(std::string_view(text).substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    if (!v) throw bad("via", "'" + text + "' is not t,x,y,z[,sigma] (finite numbers, comma-separated)");
    out.push_back(*v);
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

}  // namespace

DistributionRequest distribution_request(const QueryReader& q) {
  DistributionRequest out;
  if (q.has("spread")) {
    const auto s = q.text("spread");
    if (*s != "1" && *s != "0" && *s != "true" && *s != "false") throw bad("spread", "spread must be 1 or 0");
    out.spread = *s == "1" || *s == "true";
  }
  if (const auto v = q.text("via")) {
    std::size_t at = 0;
    while (true) {
      const std::size_t semicolon = v->find(';', at);
      const std::vector<double> n = numbers(v->substr(at, semicolon == std::string::npos ? std::string::npos : semicolon - at));
      if (n.size() != 4 && n.size() != 5) throw bad("via", "a via-point is t,x,y,z or t,x,y,z,sigma");
      out.via.push_back({n[0], Vec3(n[1], n[2], n[3]), n.size() == 5 ? n[4] : 0.0});
      if (out.via.size() > kMaxViaPoints) throw bad("via", "at most " + std::to_string(kMaxViaPoints) + " via-points");
      if (semicolon == std::string::npos) break;
      at = semicolon + 1;
    }
  }
  return out;
}

namespace {

// Distributions of the versions served lately (~20 kB each for a skill from five demos, its aligned
// demos not built); set
// MIMIC_DISTRIBUTION_MEMO=0 to read and parse one for every request.
VersionMemo<Promp>& distribution_memo() {
  static VersionMemo<Promp> memo([] {
    const char* v = std::getenv("MIMIC_DISTRIBUTION_MEMO");
    return v && std::string(v) == "0" ? std::size_t{0} : std::size_t{256};
  }());
  return memo;
}

}  // namespace

std::shared_ptr<const Promp> version_distribution(App& app, const std::string& library, const std::string& skill,
                                                  std::int64_t version, const std::string& digest, const Skill& mean,
                                                  const std::string& field) {
  return distribution_memo().get({library, skill, version, digest}, [&] {
    const auto document = app.store().version_distribution(library, skill, version);
    if (!document)
      throw ApiError(http::status::unprocessable_entity, "no_distribution",
                     "version " + std::to_string(version) + " was learned from one demo: it has no distribution (" + field +
                         " needs a version learned from several, docs/promp.md)",
                     field);
    // Its aligned demos are the explorer's (aligned_demos.cpp), not the spread's: left unbuilt.
    const Json j = Json::parse(*document, [](int depth, Json::parse_event_t event, const Json& parsed) {
      return !(depth == 1 && event == Json::parse_event_t::key && parsed == "aligned");
    }, false);
    if (j.is_discarded()) throw InputError("distribution", "the stored distribution is not JSON");
    return promp_from_json(j, mean);
  });
}

void forget_distributions(const std::string& library, const std::optional<std::string>& skill) {
  distribution_memo().forget(library, skill);
}

ServedDistribution apply_distribution(App& app, const std::string& library, const std::string& skill,
                                      PreparedTrajectory& prepared, const DistributionRequest& asked,
                                      const std::string& via_text) {
  ServedDistribution out;
  if (!asked.any()) return out;
  out.promp = version_distribution(app, library, skill, prepared.version, prepared.digest, prepared.model->skill(),
                                   asked.via.empty() ? "spread" : "via");
  if (asked.via.empty()) return out;
  if (asked.spread) {
    // prepared.model is the version's skill compiled, the distribution's mean (promp_from_json).
    out.given = condition_distribution(*out.promp, asked.via, prepared.request, prepared.model.get());
    prepared.model = std::make_shared<const SkillModel>(compiled_mean(*out.given));
  } else {
    prepared.model = std::make_shared<const SkillModel>(conditioned_model(*out.promp, asked.via, prepared.request, prepared.model.get()));
  }
  prepared.digest += "|via=" + via_text;
  return out;
}

std::vector<SampleSpread> spread_of(const ServedDistribution& d, const PreparedTrajectory& prepared,
                                    const plan::PlannedTrajectory& planned) {
  RolloutRequest as_served = prepared.request;
  as_served.duration = planned.requested_duration * planned.limited.scale.factor;
  const Trajectory& traj = planned.limited.trajectory;
  return d.given ? served_spread(*d.promp, *d.given, as_served, traj) : served_spread(*d.promp, as_served, traj);
}

void append_spread_members(std::string& members, const std::vector<SampleSpread>& spread, NumberFormat f) {
  for (const char* name : {"position_std", "orientation_std"}) {
    const bool position = name[0] == 'p';
    members += ",\"";
    members += name;
    members += "\":[";
    for (std::size_t i = 0; i < spread.size(); ++i) {
      const Vec3& v = position ? spread[i].position_std : spread[i].orientation_std;
      members += i ? ",[" : "[";
      for (int a = 0; a < 3; ++a) {
        if (a) members += ',';
        append_number(members, v[a], f);
      }
      members += ']';
    }
    members += ']';
  }
}

std::string with_spread_columns(const std::string& csv, const std::vector<SampleSpread>& spread, NumberFormat f) {
  std::string out;
  out.reserve(csv.size() + spread.size() * 60);
  std::size_t at = 0, row = 0;
  while (at < csv.size()) {
    const std::size_t end = csv.find('\n', at);
    const std::string_view line = std::string_view(csv).substr(at, end == std::string::npos ? std::string::npos : end - at);
    out += line;
    if (row == 0) {
      out += ",sx,sy,sz,srx,sry,srz";
    } else if (row - 1 < spread.size()) {
      const SampleSpread& s = spread[row - 1];
      for (const Vec3* v : {&s.position_std, &s.orientation_std})
        for (int a = 0; a < 3; ++a) {
          out += ',';
          append_number(out, (*v)[a], f);
        }
    }
    out += '\n';
    ++row;
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return out;
}

}  // namespace mimic::server
