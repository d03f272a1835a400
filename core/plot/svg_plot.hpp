#pragma once
// Time-series plots as SVG, the way the paper draws its figures: stacked panels sharing a time
// axis, each with its label and units, its value range, and the series in it (what `mimic
// execute --plot` and `mimic track --plot` write). A string out: no I/O.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mimic {

struct PlotSeries {
  std::string name;   // in the legend
  std::string color;  // an SVG colour
  bool dashed = false;
  std::vector<double> t, value;  // equal lengths; non-finite values are skipped
};

struct PlotPanel {
  std::string label;  // with units: "yaw [deg]"
  std::vector<PlotSeries> series;
  std::optional<std::pair<double, double>> range;  // fixed value range; else the data's
};

std::string svg_plot(const std::string& title, const std::vector<PlotPanel>& panels);

}  // namespace mimic
