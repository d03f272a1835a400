// The paper's Fig. 4 for a track (mimic track --plot): raw vs filtered angles, distance, grasp.
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "core/plot/svg_plot.hpp"
#include "learn/features/track/track_plot.hpp"
#include "tests/support/text_count.hpp"

using namespace mimic;

TEST(TrackPlot, RawAgainstFilteredAnglesDistanceThresholdsAndGrasp) {
  HandTrack raw;
  raw.grasp_measure = GraspMeasure::shape;
  raw.grasp_threshold = 0.05;
  raw.grasp_release_threshold = 0.06;
  for (int i = 0; i < 30; ++i) {
    HandSample s;
    s.t = i / 10.0;
    s.valid = i != 12;  // one gap: a break in the lines
    s.euler = {0.1 * i + 0.05 * (i % 2), 0.2, -0.1};
    s.thumb_index = i < 15 ? 0.08 : 0.03;
    s.grasp = i >= 15;
    raw.samples.push_back(s);
  }
  HandTrack filtered = raw;
  filtered.filter_window = 3;
  const std::string svg = track_plot_svg(raw, filtered, "demo <1>");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* label : {"yaw [deg]", "pitch [deg]", "roll [deg]", "rotation from the frame before [deg]", "thumb-index distance [m] (shape)",
                            "grasp (1 closed)", "time [s]", "mean filter, k = 3", "closes below", "reopens above"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_NE(svg.find("demo &lt;1&gt;"), std::string::npos);  // the title escaped
  // Three angle panels and the turn between frames x (raw, filtered) + distance (raw, two
  // levels) + grasp.
  EXPECT_EQ(fixtures::count_of(svg, "<polyline"), 4u * 2 + 3 + 1);
  // The gap drops a point: 29 of 30 in each angle line.
  const auto first = svg.find("points=\"") + 8;
  const std::string points = svg.substr(first, svg.find('"', first) - first);
  EXPECT_EQ(fixtures::count_of(points, ","), 29u);
}

TEST(TrackPlot, TheRotationPanelGivesTheMedianAndLargestTurnRawAndFiltered) {
  HandTrack raw;
  for (int i = 0; i < 11; ++i) {
    HandSample s;
    s.t = i / 10.0;
    s.valid = true;
    s.hand = quat_z((i * 2 + (i == 5 ? 30 : 0)) * std::numbers::pi / 180);  // 2 deg a frame, one 30 deg spike
    s.euler = euler_from_quat(s.hand);
    raw.samples.push_back(s);
  }
  HandTrack filtered = raw;
  for (int i = 0; i < 11; ++i) filtered.samples[i].hand = quat_z(i * 2 * std::numbers::pi / 180);
  filtered.filter_window = 3;
  const std::string svg = track_plot_svg(raw, filtered, "turns");
  // Raw: eight 2 degree turns, 32 onto the spike and 28 off it; filtered: ten of 2 degrees.
  EXPECT_NE(svg.find("rotation from the frame before [deg] (median 2.0 -&gt; 2.0, max 32.0 -&gt; 2.0)"), std::string::npos);
}

TEST(TrackPlot, EmptyPanelsStillMakeADocument) {
  const std::string svg = svg_plot("nothing", {PlotPanel{"x [m]", {}, std::nullopt}});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}
