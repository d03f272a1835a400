#include "core/plot/pose_plot.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/geometry/rotation.hpp"
#include "core/plot/svg_plot.hpp"

namespace mimic {
namespace {

constexpr double kToDeg = 180 / std::numbers::pi;
constexpr const char* kDemoColor = "#27ae60";


// The seven channels of a pose series: X, Y, Z; the hand's yaw, pitch and roll in degrees (the
// paper's Fig. 5 angles, yaw and roll unwrapped so a turn through 180 deg is no jump of 360);
// the gripper. Gaps (non-finite samples) stay gaps.
std::array<std::vector<double>, 7> channels(const std::vector<Vec3>& position, const std::vector<Quat>& orientation,
                                            const std::vector<double>& gripper) {
  std::array<std::vector<double>, 7> out;
  double last[3] = {NAN, NAN, NAN};
  for (std::size_t i = 0; i < position.size(); ++i) {
    for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(a)].push_back(position[i][a]);
    double angle[3] = {NAN, NAN, NAN};
    if (orientation[i].coeffs().allFinite()) {
      const EulerYpr e = euler_from_quat(hand_from_gripper(orientation[i]));
      angle[0] = e.yaw, angle[1] = e.pitch, angle[2] = e.roll;
      for (int a : {0, 2})
        if (std::isfinite(last[a])) angle[a] -= 2 * std::numbers::pi * std::round((angle[a] - last[a]) / (2 * std::numbers::pi));
      for (int a = 0; a < 3; ++a) last[a] = angle[a];
    }
    for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(3 + a)].push_back(angle[a] * kToDeg);
    out[6].push_back(gripper[i]);
  }
  return out;
}

}  // namespace

PoseSeries pose_series(const Trajectory& trajectory, std::string name, std::string color, bool dashed) {
  PoseSeries s{std::move(name), std::move(color), dashed, {}, {}, {}, {}};
  for (const TrajectorySample& x : trajectory.samples) {
    s.t.push_back(x.t);
    s.position.push_back(x.position);
    s.orientation.push_back(x.orientation);
    s.gripper.push_back(x.gripper);
  }
  return s;
}

DemoOverlay demo_overlay(const HandTrack& track) {
  DemoOverlay d;
  const double gap = std::numeric_limits<double>::quiet_NaN();  // a break in the lines
  for (const HandSample& s : track.samples) {
    const bool seen = s.valid || s.interpolated;
    d.t.push_back(s.t);
    d.position.push_back(seen ? s.wrist : Vec3::Constant(gap));
    d.orientation.push_back(seen ? s.gripper() : Quat(gap, gap, gap, gap));
    d.grip.push_back(seen ? (s.grasp ? 1.0 : 0.0) : gap);
    d.thumb_index.push_back(seen ? s.thumb_index : gap);
  }
  return d;
}

DemoOverlay demo_overlay(const Demonstration& demo) { return {demo.t, demo.position, demo.orientation, demo.grip, {}}; }

void fit_to_duration(DemoOverlay& d, double duration, const std::string& field) {
  if (d.t.size() < 2 || !(d.t.back() > d.t.front())) throw InputError(field, "has fewer than two samples in time");
  const double t0 = d.t.front(), scale = duration / (d.t.back() - t0);
  for (double& t : d.t) t = (t - t0) * scale;
}

std::string pose_plot_svg(const std::string& title, const std::vector<PoseSeries>& series, const std::string& gripper_label,
                          const DemoOverlay* demo) {
  const std::string labels[] = {"X [m]", "Y [m]", "Z [m]", "yaw [deg]", "pitch [deg]", "roll [deg]", gripper_label};
  std::vector<std::array<std::vector<double>, 7>> series_channels;
  for (const PoseSeries& s : series) series_channels.push_back(channels(s.position, s.orientation, s.gripper));
  const auto demo_channels = demo ? channels(demo->position, demo->orientation, demo->grip) : std::array<std::vector<double>, 7>{};
  std::vector<PlotPanel> panels;
  for (int c = 0; c < 7; ++c) {
    PlotPanel panel{labels[c], {}, std::nullopt};
    for (std::size_t k = 0; k < series.size(); ++k)
      panel.series.push_back(PlotSeries{series[k].name, series[k].color, series[k].dashed, series[k].t,
                                        series_channels[k][static_cast<std::size_t>(c)]});
    if (demo && !demo->t.empty())
      panel.series.push_back(PlotSeries{"demonstration", kDemoColor, false, demo->t, demo_channels[static_cast<std::size_t>(c)]});
    panels.push_back(std::move(panel));
  }
  if (demo && !demo->t.empty() && demo->thumb_index.size() == demo->t.size())
    panels.push_back({"thumb-index distance [m] (demonstration)",
                      {PlotSeries{"demonstration", kDemoColor, false, demo->t, demo->thumb_index}}, std::nullopt});
  return svg_plot(title, panels);
}

}  // namespace mimic
