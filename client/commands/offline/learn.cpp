// mimic learn DEMO.csv|TRACK.json [more demos...] [params...] -o skill.json
#include <cstdio>
#include <iostream>
#include <map>

#include "client/cli_values.hpp"
#include "client/commands/commands.hpp"
#include "client/commands/offline/learn_together.hpp"
#include "client/output.hpp"
#include "client/files.hpp"
#include "core/error.hpp"
#include "core/json/json_codec.hpp"
#include "learn/features/learn_from.hpp"
#include "core/csv/demonstration_csv.hpp"

namespace mimic::cli {
namespace {

std::string millimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", metres * 1000);
  return buf;
}

struct LearnOptions {
  std::vector<std::string> demos;
  std::string output, params_file, report;
  bool exclude_outliers = false;
  std::map<std::string, std::string> text;    // option name -> value, for string params
  std::map<std::string, double> numbers;      // for numeric params
  std::map<std::string, long long> integers;  // for integer params
};

Skill learn_from_file(const std::string& path, const LearnParams& params) {
  LearningInput in = read_learning_input(path);
  if (auto* track = std::get_if<HandTrack>(&in)) return learn_from_track(std::move(*track), params);
  return learn_from_trajectory(std::get<Demonstration>(std::move(in)), params);
}

// Several demonstrations: their distribution's mean (docs/promp.md), the report beside it.
void run_together(const LearnOptions& o, const LearnParams& params) {
  const Together t = learn_together(o.demos, params, o.exclude_outliers);
  write_file_atomically(o.output, to_json(t.skill).dump(1) + "\n");
  if (!o.report.empty()) write_file_atomically(o.report, t.report.dump(1) + "\n");
  if (json_output()) return print_json({{"skill", o.output}, {"tau", t.skill.tau}, {"report", t.report}});
  const Json& q = t.report["quality"];
  std::fprintf(stderr, "learned %s from %zu demonstrations (%zu used) over %.3f s: spread %s mm at mid-path, leave-one-out RMSE %s mm\n",
               o.output.c_str(), q["demos"].get<std::size_t>(), q["used"].get<std::size_t>(), t.skill.tau,
               millimetres(q["spread"]["middle"]["position"].get<double>()).c_str(), millimetres(q["loo_rmse"].get<double>()).c_str());
  for (const Json& d : q["per_demo"])
    if (d["outlier"].get<bool>())
      std::fprintf(stderr, "outlier: demonstration %zu (%s): %s\n", d["index"].get<std::size_t>() + 1,
                   o.demos[d["index"].get<std::size_t>()].c_str(), d["reason"].get<std::string>().c_str());
}

void run(const LearnOptions& o) {
  Json overrides = Json::object();
  for (const auto& [k, v] : o.integers) overrides[k] = v;
  for (const auto& [k, v] : o.numbers) overrides[k] = v;
  for (const auto& [k, v] : o.text) overrides[k] = v;
  LearnParams base;
  if (!o.params_file.empty()) {
    base = learn_params_from_json(read_json_file(o.params_file, o.params_file), {}, "params");
  }
  const LearnParams params = learn_params_from_json(overrides, base, "params");
  if (o.demos.size() > 1) return run_together(o, params);
  if (!o.report.empty() || o.exclude_outliers)
    throw InputError(o.report.empty() ? "--exclude-outliers" : "--report", "needs several demonstrations");
  const Skill skill = learn_from_file(o.demos.front(), params);
  write_file_atomically(o.output, to_json(skill).dump(1) + "\n");
  const SkillQuality& q = skill.quality;
  if (json_output())
    return print_json({{"skill", o.output}, {"demo_samples", skill.demo_samples}, {"tau", skill.tau},
                       {"quality", to_json(skill)["quality"]}});
  std::string filtered;
  if (q.filtered_rmse)
    filtered = ", " + std::to_string(*skill.params.filter_window) + "-sample mean filtered demo: RMSE " +
               millimetres(*q.filtered_rmse) + " mm";
  std::fprintf(stderr, "learned %s: %zu samples over %.3f s, reproduction RMSE %s mm (max %s mm) against the demo as given%s\n",
               o.output.c_str(), skill.demo_samples, skill.tau, millimetres(q.reproduction_rmse).c_str(),
               millimetres(q.reproduction_max).c_str(), filtered.c_str());
}

}  // namespace

void add_learn(CLI::App& app) {
  auto o = std::make_shared<LearnOptions>();
  CLI::App* cmd = app.add_subcommand("learn", "Learn a skill from a demonstration (CSV or track JSON), or from several");
  cmd->add_option("demo", o->demos, "t,x,y,z[,qw,qx,qy,qz][,grip] CSV, or a hand track .json; several: one skill from all (docs/promp.md)")
      ->required();
  cmd->add_option("--report", o->report, "With several demos: write the quality report here (JSON)");
  cmd->add_flag("--exclude-outliers", o->exclude_outliers, "With several demos: learn without those flagged as outliers");
  cmd->add_option("-o,--output", o->output, "Skill file to write (JSON)")->required();
  cmd->add_option("--params", o->params_file, "Learning parameters as JSON (options below override)");
  auto integer = [&](const char* flag, const char* key, const char* help) {
    cmd->add_option_function<long long>(flag, [o, key](long long v) { o->integers[key] = v; }, help);
  };
  auto number = [&](const char* flag, const char* key, const char* help) {
    cmd->add_option_function<double>(flag, [o, key](double v) { o->numbers[key] = v; }, help);
  };
  auto text = [&](const char* flag, const char* key, const char* help) {
    cmd->add_option_function<std::string>(flag, [o, key](const std::string& v) { o->text[key] = v; }, help);
  };
  integer("--bases", "bases", "Number of basis functions (2..500, default 30)");
  number("--stiffness", "stiffness", "DMP stiffness K (default 156.25)");
  number("--damping", "damping", "DMP damping D (default critically damped, 2 sqrt(K))");
  number("--alpha-s", "alpha_s", "Phase decay alpha_s (default ln 100: s(tau) = 0.01)");
  text("--formulation", "formulation", "scaled (default: arrives at tau), modified (Pastor 2009) or original (Ijspeert 2002)");
  text("--regression", "regression", "position (default: on the rolled-out positions), ridge (on forcing targets) or lwr (the paper's)");
  number("--ridge-lambda", "ridge_lambda", "Ridge regularization (default 1e-9; relative to the design's scale with position regression)");
  text("--integrator", "integrator", "rk4 (default) or euler");
  integer("--filter-window", "filter_window", "Mean filter window k (1 = off; default 10 for a raw hand track, off for a CSV)");
  cmd->add_option_function<std::string>(
      "--grasp-threshold",
      [o](const std::string& v) {
        if (const auto d = parse_grasp_threshold(v, "--grasp-threshold")) o->numbers["grasp_threshold"] = *d;
        else o->text["grasp_threshold"] = v;
      },
      "Thumb-index distance that closes the grasp, m, or auto (default: from the demonstration)");
  number("--grasp-release", "grasp_release_threshold", "With a fixed threshold: the distance that reopens it, m");
  number("--grasp-dwell", "grasp_dwell", "A close or release held shorter is ignored, s (default 0.3)");
  text("--orientation", "orientation", "replay (default, the paper), dmp (quaternion DMP) or euler (Euler-angle DMP)");
  text("--orientation-follows", "orientation_follows",
       "demo (default: the demo's, the paper's), heading (turned with the path's turn about the vertical) or path (with the path's whole turn)");
  text("--grip-approach", "grip_approach",
       "hand (default: near each grip the path turns as the hand does, so the hand meets the object as in the demo) or path (the scaled path throughout)");
  text("--orientation-feature", "orientation_feature", "palm or paper (default: the track's)");
  number("--max-gap", "max_gap", "Longest gap in a hand track to interpolate, s (default 0.5)");
  cmd->callback([o] { run(*o); });
}

}  // namespace mimic::cli
