#include "core/learn_params.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "core/error.hpp"

namespace mimic {
namespace {

std::string number(double v) {
  std::ostringstream os;
  os << std::setprecision(8) << v;
  return os.str();
}

void require_range(const char* field, double v, double lo, double hi, bool lo_open = false) {
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
  if (!ok)
    throw InputError(field, "must be a finite number in " + std::string(lo_open ? "(" : "[") +
                                number(lo) + ", " + number(hi) + "], got " + number(v));
}

template <class E, std::size_t N>
E parse_enum(const std::string& s, const std::string& field, const std::array<E, N>& all) {
  std::string names;
  for (E e : all) {
    if (s == to_string(e)) return e;
    names += (names.empty() ? "" : ", ") + std::string(to_string(e));
  }
  throw InputError(field, "must be one of " + names + ", got '" + s + "'");
}

}  // namespace

int default_track_filter_window(double frame_period) {
  if (!(frame_period > 0)) return 1;
  return static_cast<int>(std::clamp(std::round(LearnParams::kTrackFilterSeconds / frame_period), 1.0, 301.0));
}

int LearnParams::track_filter_window(double frame_period) const {
  return filter_window.value_or(default_track_filter_window(frame_period));
}

bool is_learn_param(const std::string& key) {
  static const std::array<const char*, 20> names = {
      "bases", "stiffness", "damping", "alpha_s", "formulation", "regression", "ridge_lambda",
      "integrator", "filter_window", "grasp_threshold", "grasp_release_threshold", "grasp_measure",
      "grasp_dwell", "max_hand_speed", "max_hand_angular_speed", "orientation", "orientation_follows", "grip_approach",
      "orientation_feature", "max_gap"};
  for (const char* n : names)
    if (key == n) return true;
  return false;
}

double LearnParams::damping_or_default() const {
  return damping ? *damping : 2.0 * std::sqrt(stiffness);
}

GraspMeasure LearnParams::grasp_measure_or_default() const {
  return grasp_measure.value_or(grasp_threshold ? GraspMeasure::shape : GraspMeasure::closure);
}

void LearnParams::validate() const {
  require_range("bases", bases, 2, 500);
  require_range("stiffness", stiffness, 0, 1e6, true);
  if (damping) require_range("damping", *damping, 0, 1e4);
  require_range("alpha_s", alpha_s, 0, 50, true);
  require_range("ridge_lambda", ridge_lambda, 0, 1e6);
  if (filter_window) require_range("filter_window", *filter_window, 1, 301);
  if (grasp_threshold) require_range("grasp_threshold", *grasp_threshold, 0.001, 1.0);
  if (grasp_release_threshold) {
    if (!grasp_threshold)
      throw InputError("grasp_release_threshold", "needs a fixed grasp_threshold (auto sets its own hysteresis)");
    require_range("grasp_release_threshold", *grasp_release_threshold, 0.001, 1.0);
    if (*grasp_release_threshold < *grasp_threshold)
      throw InputError("grasp_release_threshold", "must not be below grasp_threshold");
  }
  require_range("grasp_dwell", grasp_dwell, 0, 10);
  require_range("max_hand_speed", max_hand_speed, 0, 100, true);
  require_range("max_hand_angular_speed", max_hand_angular_speed, 0, 1000, true);
  require_range("max_gap", max_gap, 0, 60);
}

const char* to_string(Formulation v) {
  return v == Formulation::original ? "original" : v == Formulation::modified ? "modified" : "scaled";
}
const char* to_string(Regression v) {
  return v == Regression::position ? "position" : v == Regression::ridge ? "ridge" : "lwr";
}
const char* to_string(Integrator v) { return v == Integrator::rk4 ? "rk4" : "euler"; }
const char* to_string(OrientationMode v) {
  return v == OrientationMode::replay ? "replay" : v == OrientationMode::dmp ? "dmp" : "euler";
}
const char* to_string(OrientationFollows v) {
  return v == OrientationFollows::path ? "path" : v == OrientationFollows::heading ? "heading" : "demo";
}
const char* to_string(GripApproach v) { return v == GripApproach::hand ? "hand" : "path"; }
const char* to_string(OrientationFeature v) {
  return v == OrientationFeature::paper ? "paper" : "palm";
}

const char* to_string(GraspMeasure v) {
  return v == GraspMeasure::closure ? "closure" : v == GraspMeasure::shape ? "shape" : "depth";
}

Formulation parse_formulation(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{Formulation::scaled, Formulation::modified, Formulation::original});
}
Regression parse_regression(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{Regression::position, Regression::ridge, Regression::lwr});
}
Integrator parse_integrator(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{Integrator::rk4, Integrator::euler});
}
OrientationMode parse_orientation_mode(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{OrientationMode::replay, OrientationMode::dmp, OrientationMode::euler});
}
OrientationFollows parse_orientation_follows(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{OrientationFollows::path, OrientationFollows::heading, OrientationFollows::demo});
}
GripApproach parse_grip_approach(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{GripApproach::hand, GripApproach::path});
}
OrientationFeature parse_orientation_feature(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{OrientationFeature::paper, OrientationFeature::palm});
}
GraspMeasure parse_grasp_measure(const std::string& s, const std::string& field) {
  return parse_enum(s, field, std::array{GraspMeasure::closure, GraspMeasure::shape, GraspMeasure::depth});
}

}  // namespace mimic
