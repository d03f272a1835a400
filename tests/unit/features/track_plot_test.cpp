// The paper's Fig. 4 for a track (mimic track --plot): raw vs filtered angles, distance, grasp.
#include <gtest/gtest.h>

#include <string>

#include "core/svg_plot.hpp"
#include "learn/features/track_plot.hpp"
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
  for (const char* label : {"yaw [deg]", "pitch [deg]", "roll [deg]", "thumb-index distance [m] (shape)",
                            "grasp (1 closed)", "time [s]", "mean filter, k = 3", "closes below", "reopens above"})
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  EXPECT_NE(svg.find("demo &lt;1&gt;"), std::string::npos);  // the title escaped
  // Three angle panels x (raw, filtered) + distance (raw, two levels) + grasp.
  EXPECT_EQ(fixtures::count_of(svg, "<polyline"), 3u * 2 + 3 + 1);
  // The gap drops a point: 29 of 30 in each angle line.
  const auto first = svg.find("points=\"") + 8;
  const std::string points = svg.substr(first, svg.find('"', first) - first);
  EXPECT_EQ(fixtures::count_of(points, ","), 29u);
}

TEST(TrackPlot, EmptyPanelsStillMakeADocument) {
  const std::string svg = svg_plot("nothing", {PlotPanel{"x [m]", {}, std::nullopt}});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}
