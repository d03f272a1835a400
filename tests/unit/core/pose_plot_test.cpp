// The paper's Fig. 5 (core/plot/pose_plot.hpp): a trajectory beside its demonstration, the hand's
// angles, the gripper and the demonstration's thumb-index distance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/plot/pose_plot.hpp"
#include "core/geometry/rotation.hpp"
#include "tests/support/text_count.hpp"

using namespace mimic;

namespace {
// The points of the n-th polyline (0-based), as "x,y" pairs.
std::size_t points_in_polyline(const std::string& svg, std::size_t n) {
  std::size_t at = 0;
  for (std::size_t i = 0; i <= n; ++i) at = svg.find("<polyline", at + 1);
  const auto first = svg.find("points=\"", at) + 8;
  return fixtures::count_of(svg.substr(first, svg.find('"', first) - first), ",");
}

Trajectory line(std::size_t n) {
  Trajectory t;
  for (std::size_t i = 0; i < n; ++i) {
    TrajectorySample s;
    s.t = 0.1 * static_cast<double>(i);
    s.position = Vec3(0.3 + 0.01 * static_cast<double>(i), 0, 0.2);
    s.orientation = gripper_from_hand(quat_z(0.02 * static_cast<double>(i)));
    s.gripper = i > n / 2 ? 1 : 0;
    t.samples.push_back(s);
  }
  return t;
}
}  // namespace

TEST(PosePlot, TrajectoryBesideItsHandTrackDemonstration) {
  HandTrack track;
  for (int i = 0; i < 12; ++i) {
    HandSample s;
    s.t = 5 + 0.5 * i;  // its own clock: fitted onto the trajectory's duration
    s.valid = i != 4;   // one gap: a break in every line
    s.wrist = Vec3(0.3, 0.01 * i, 0.2);
    s.hand = quat_z(0.05 * i);
    s.thumb_index = i < 6 ? 0.09 : 0.03;
    s.grasp = i >= 6;
    track.samples.push_back(s);
  }
  DemoOverlay demo = demo_overlay(track);
  EXPECT_TRUE(std::isnan(demo.position[4].x()));
  fit_to_duration(demo, 2.0, "demo");
  EXPECT_DOUBLE_EQ(demo.t.front(), 0);
  EXPECT_DOUBLE_EQ(demo.t.back(), 2.0);
  const std::string svg = pose_plot_svg("skill <v1>", {pose_series(line(21), "generated", "#1f5fbf", false)},
                                        "gripper [1 closed]", &demo);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* label : {"X [m]", "Y [m]", "Z [m]", "yaw [deg]", "pitch [deg]", "roll [deg]", "gripper [1 closed]",
                            "thumb-index distance [m] (demonstration)", "generated", "demonstration", "time [s]"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_NE(svg.find("skill &lt;v1&gt;"), std::string::npos);
  // Seven panels x (trajectory, demonstration), then the distance.
  EXPECT_EQ(fixtures::count_of(svg, "<polyline"), 7u * 2 + 1);
  EXPECT_EQ(points_in_polyline(svg, 0), 21u);  // X of the trajectory: every sample
  EXPECT_EQ(points_in_polyline(svg, 1), 11u);  // X of the demonstration: the gap dropped
  EXPECT_EQ(points_in_polyline(svg, 7), 11u);  // yaw of the demonstration
  EXPECT_EQ(points_in_polyline(svg, 14), 11u);  // its thumb-index distance
}

TEST(PosePlot, TrajectoryDemonstrationsHaveNoDistancePanel) {
  Demonstration d;
  for (int i = 0; i < 5; ++i) {
    d.t.push_back(i);
    d.position.push_back(Vec3::Zero());
    d.orientation.push_back(Quat::Identity());
    d.grip.push_back(0);
  }
  const DemoOverlay demo = demo_overlay(d);
  const std::string svg = pose_plot_svg("t", {pose_series(line(5), "a", "#000", true)}, "g", &demo);
  EXPECT_EQ(svg.find("thumb-index"), std::string::npos);
  EXPECT_EQ(fixtures::count_of(svg, "<polyline"), 7u * 2);
  EXPECT_EQ(fixtures::count_of(pose_plot_svg("t", {pose_series(line(5), "a", "#000", true)}, "g"), "<polyline"), 7u);
}

TEST(PosePlot, HandAnglesNotTheGrippersAreDrawn) {
  // A flat hand turned 30 deg about the vertical: yaw 30, pitch 0 (the gripper frame's own
  // angles would read pitch 90).
  Trajectory t = line(2);
  for (auto& s : t.samples) s.orientation = gripper_from_hand(quat_z(30 * std::numbers::pi / 180));
  const std::string svg = pose_plot_svg("t", {pose_series(t, "a", "#000", false)}, "g");
  // Each panel prints its range after its label: a constant series gets +-0.5 around its
  // value, padded 5 %.
  auto top_of_panel = [&](const std::string& label) {
    const auto at = svg.find("text-anchor=\"end\">", svg.find(label)) + 18;
    return std::stod(svg.substr(at, svg.find('<', at) - at));
  };
  EXPECT_NEAR(top_of_panel("yaw [deg]"), 30.55, 0.06);  // printed to 3 digits
  EXPECT_NEAR(top_of_panel("pitch [deg]"), 0.55, 0.01);  // not the gripper frame's 90
  EXPECT_NEAR(top_of_panel("roll [deg]"), 0.55, 0.01);
}

TEST(PosePlot, AnglesAreUnwrappedAcrossAHalfTurn) {
  // Yaw 170 -> 190 deg: drawn as 20 deg of turning, not as a jump from 180 to -180.
  Trajectory t = line(21);
  for (std::size_t i = 0; i < t.size(); ++i)
    t.samples[i].orientation = gripper_from_hand(quat_z((170.0 + static_cast<double>(i)) * std::numbers::pi / 180));
  const std::string svg = pose_plot_svg("t", {pose_series(t, "a", "#000", false)}, "g");
  const auto at = svg.find("text-anchor=\"end\">", svg.find("yaw [deg]")) + 18;
  const double top = std::stod(svg.substr(at, svg.find('<', at) - at));
  EXPECT_NEAR(top, 191, 1);  // 190 plus 5 % of the 20 deg range
}

TEST(PosePlot, ADemonstrationNeedsTwoSamplesInTime) {
  DemoOverlay d;
  d.t = {1.0};
  try {
    fit_to_duration(d, 2.0, "demo.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "demo.json");
  }
}
