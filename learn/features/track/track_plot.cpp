#include "learn/features/track/track_plot.hpp"

#include <cstdio>
#include <limits>
#include <numbers>

#include "core/plot/svg_plot.hpp"
#include "learn/features/track/track_jitter.hpp"

namespace mimic {
namespace {

constexpr double kDeg = 180 / std::numbers::pi;

// A gap (neither observed nor interpolated) is a break in the line.
double shown(const HandSample& s, double v) {
  return s.valid || s.interpolated ? v : std::numeric_limits<double>::quiet_NaN();
}

PlotSeries series(const HandTrack& track, const char* name, const char* color, bool dashed, double (*get)(const HandSample&)) {
  PlotSeries out{name, color, dashed, {}, {}};
  for (const HandSample& s : track.samples) {
    out.t.push_back(s.t);
    out.value.push_back(shown(s, get(s)));
  }
  return out;
}

PlotSeries level(const HandTrack& track, const char* name, const char* color, double v) {
  PlotSeries out{name, color, true, {}, {}};
  if (track.samples.empty()) return out;
  out.t = {track.samples.front().t, track.samples.back().t};
  out.value = {v, v};
  return out;
}

}  // namespace

std::string track_plot_svg(const HandTrack& raw, const HandTrack& filtered, const std::string& title) {
  const std::string k = std::to_string(filtered.filter_window);
  const std::string smoothed = filtered.filter_window > 1 ? "mean filter, k = " + k : "raw (no filter)";
  auto angle = [&](const char* label, double (*get)(const HandSample&)) {
    return PlotPanel{label, {series(raw, "raw", "#7f8c8d", true, get), series(filtered, smoothed.c_str(), "#c0392b", false, get)}, std::nullopt};
  };
  std::vector<PlotPanel> panels = {
      angle("yaw [deg]", [](const HandSample& s) { return s.euler.yaw * kDeg; }),
      angle("pitch [deg]", [](const HandSample& s) { return s.euler.pitch * kDeg; }),
      angle("roll [deg]", [](const HandSample& s) { return s.euler.roll * kDeg; }),
  };
  // The orientation's jitter: the hand's rotation from each observed frame to the next.
  const TurnStats tr = turn_stats(raw), tf = turn_stats(filtered);
  char label[160];
  std::snprintf(label, sizeof label, "rotation from the frame before [deg] (median %.1f -> %.1f, max %.1f -> %.1f)", tr.median,
                tf.median, tr.max, tf.max);
  auto turns = [&](const HandTrack& track, const char* name, const char* color, bool dashed) {
    PlotSeries out{name, color, dashed, {}, frame_turns_deg(track)};
    for (const HandSample& s : track.samples) out.t.push_back(s.t);
    return out;
  };
  panels.push_back({label, {turns(raw, "raw", "#7f8c8d", true), turns(filtered, smoothed.c_str(), "#c0392b", false)}, std::nullopt});
  const bool closure = raw.grasp_measure == GraspMeasure::closure;
  PlotPanel distance{closure ? "hand opening (closure: 1 - mean finger flexion / 90 deg)"
                             : "thumb-index distance [m] (" + std::string(to_string(raw.grasp_measure)) + ")",
                     {series(raw, "raw", "#7f8c8d", true,
                             closure ? [](const HandSample& s) { return s.grasp_signal(GraspMeasure::closure); }
                                     : [](const HandSample& s) { return s.thumb_index; })},
                     std::nullopt};
  distance.series.push_back(level(raw, "closes below", "#1f5fbf", raw.grasp_threshold));
  if (raw.grasp_release_threshold != raw.grasp_threshold)
    distance.series.push_back(level(raw, "reopens above", "#27ae60", raw.grasp_release_threshold));
  panels.push_back(std::move(distance));
  panels.push_back({"grasp (1 closed)",
                    {series(filtered, "grasp", "#8e44ad", false, [](const HandSample& s) { return s.grasp ? 1.0 : 0.0; })},
                    std::pair(0.0, 1.0)});
  return svg_plot(title, panels);
}

}  // namespace mimic
