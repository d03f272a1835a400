#include "core/pose_plot.hpp"

#include <limits>
#include <numbers>

#include "core/error.hpp"
#include "core/rotation.hpp"
#include "core/svg_plot.hpp"

namespace mimic {
namespace {

constexpr double kToDeg = 180 / std::numbers::pi;
constexpr const char* kDemoColor = "#27ae60";


// One channel of a pose: position axis 0-2, hand angle 3-5 (degrees), gripper 6.
double channel(int c, const Vec3& p, const Quat& q, double gripper) {
  if (c < 3) return p[c];
  if (c == 6) return gripper;
  if (!q.coeffs().allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const EulerYpr e = euler_from_quat(hand_from_gripper(q));  // the paper's Fig. 5 angles
  return (c == 3 ? e.yaw : c == 4 ? e.pitch : e.roll) * kToDeg;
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
    d.orientation.push_back(seen ? s.gripper : Quat(gap, gap, gap, gap));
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
  std::vector<PlotPanel> panels;
  for (int c = 0; c < 7; ++c) {
    PlotPanel panel{labels[c], {}, std::nullopt};
    for (const PoseSeries& s : series) {
      PlotSeries line{s.name, s.color, s.dashed, s.t, {}};
      for (std::size_t i = 0; i < s.t.size(); ++i) line.value.push_back(channel(c, s.position[i], s.orientation[i], s.gripper[i]));
      panel.series.push_back(std::move(line));
    }
    if (demo && !demo->t.empty()) {
      PlotSeries line{"demonstration", kDemoColor, false, demo->t, {}};
      for (std::size_t i = 0; i < demo->t.size(); ++i)
        line.value.push_back(channel(c, demo->position[i], demo->orientation[i], demo->grip[i]));
      panel.series.push_back(std::move(line));
    }
    panels.push_back(std::move(panel));
  }
  if (demo && !demo->t.empty() && demo->thumb_index.size() == demo->t.size())
    panels.push_back({"thumb-index distance [m] (demonstration)",
                      {PlotSeries{"demonstration", kDemoColor, false, demo->t, demo->thumb_index}}, std::nullopt});
  return svg_plot(title, panels);
}

}  // namespace mimic
