#include "client/limits_summary.hpp"

#include <cstdio>

namespace mimic::cli {

std::string limits_summary(const nlohmann::json& d) {
  const std::string robot = d.value("limits", std::string("none"));
  if (robot == "none" || !d.contains("feasibility")) return "limits: none (the raw DMP, not checked against a robot)";
  const auto& f = d["feasibility"];
  std::string out = "limits: " + robot + (f.value("within_limits", false) ? ", within every limit" : ", PAST A LIMIT");
  if (!f.value("joints_checked", false)) out += " (Cartesian only)";
  char buf[200];
  if (d.contains("time_scaling")) {
    const auto& s = d["time_scaling"];
    const double factor = s.value("factor", 1.0);
    if (factor > 1) {
      std::snprintf(buf, sizeof buf, "; time-scaled %.3gx by %s (%.3g s -> %.3g s)", factor,
                    s["binding_limit"].is_string() ? s["binding_limit"].get<std::string>().c_str() : "?",
                    s.value("requested_duration", 0.0), s.value("duration", 0.0));
      out += buf;
    } else {
      out += "; as asked (not time-scaled)";
    }
  }
  // The tightest rate limit (the highest peak / limit).
  std::string tightest;
  double best = -1;
  for (const auto& [name, p] : f["peaks"].items()) {
    if (name == "joint_position" || !p["limit"].is_number() || p["limit"].get<double>() <= 0) continue;
    const double ratio = p["peak"].get<double>() / p["limit"].get<double>();
    if (ratio > best) {
      best = ratio;
      std::snprintf(buf, sizeof buf, "%s%s%s %.3g of %.3g %s (%.0f %%)", name.c_str(), p.contains("joint") ? " " : "",
                    p.contains("joint") ? p["joint"].get<std::string>().c_str() : "", p["peak"].get<double>(),
                    p["limit"].get<double>(), p["unit"].get<std::string>().c_str(), 100 * ratio);
      tightest = buf;
    }
  }
  if (!tightest.empty()) out += "; tightest: " + tightest;
  if (f["peaks"].contains("joint_position")) {
    const auto& p = f["peaks"]["joint_position"];
    std::snprintf(buf, sizeof buf, "; joint margin %.3g rad (%s)", p["margin"].get<double>(),
                  p.contains("joint") ? p["joint"].get<std::string>().c_str() : "?");
    out += buf;
  }
  if (f.value("turned_about_approach", false)) out += "; the tool turned by pi about its approach (the same grasp; the skill's own leaves a joint's range)";
  return out;
}

}  // namespace mimic::cli
