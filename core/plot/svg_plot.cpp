#include "core/plot/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "core/plot/append_printf.hpp"

namespace mimic {
namespace {


std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  return out;
}

}  // namespace

std::string svg_plot(const std::string& title, const std::vector<PlotPanel>& panels) {
  const double width = 900, panel_h = 130, left = 60, right = 20, top = 40, gap = 22;
  const double height = top + static_cast<double>(panels.size()) * (panel_h + gap) + 30;
  std::string out;
  append_printf(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"11\">\n",
         width, height);
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  append_printf(out, "<text x=\"%.0f\" y=\"22\" font-size=\"14\">", left);
  out += escaped(title) + "</text>\n";
  // The legend: each series name once, in its colour and dash.
  std::vector<const PlotSeries*> legend;
  std::set<std::string> seen;
  for (const PlotPanel& p : panels)
    for (const PlotSeries& s : p.series)
      if (seen.insert(s.name).second) legend.push_back(&s);
  // About 6.5 px per character at 11 px, plus the line sample.
  const auto item_width = [](const PlotSeries* s) { return 40 + 6.5 * static_cast<double>(s->name.size()); };
  double lx = width - right;
  for (const PlotSeries* s : legend) lx -= item_width(s);
  for (const PlotSeries* s : legend) {
    append_printf(out, "<line x1=\"%.0f\" y1=\"18\" x2=\"%.0f\" y2=\"18\" stroke=\"%s\"%s/>", lx, lx + 24, s->color.c_str(),
           s->dashed ? " stroke-dasharray=\"5,3\"" : "");
    append_printf(out, "<text x=\"%.0f\" y=\"22\" fill=\"%s\">", lx + 28, s->color.c_str());
    out += escaped(s->name) + "</text>\n";
    lx += item_width(s);
  }
  double t0 = 1e300, t1 = -1e300;
  for (const PlotPanel& p : panels)
    for (const PlotSeries& s : p.series)
      for (double t : s.t) t0 = std::min(t0, t), t1 = std::max(t1, t);
  if (!(t1 >= t0)) return out + "</svg>\n";
  t1 = std::max(t1, t0 + 1e-6);
  const auto px = [&](double t) { return left + (t - t0) / (t1 - t0) * (width - left - right); };
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const double y0 = top + static_cast<double>(p) * (panel_h + gap);
    double lo = 1e300, hi = -1e300;
    for (const PlotSeries& s : panels[p].series)
      for (double v : s.value)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    if (panels[p].range) std::tie(lo, hi) = *panels[p].range;
    if (!(hi > lo)) {
      lo = (lo < 1e300 ? lo : 0) - 0.5;
      hi = lo + 1;
    }
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    const auto py = [&](double v) { return y0 + panel_h - (v - lo) / (hi - lo) * panel_h; };
    append_printf(out, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" stroke=\"#888\"/>\n", left, y0,
           width - left - right, panel_h);
    append_printf(out, "<text x=\"%.1f\" y=\"%.1f\" font-weight=\"bold\">", left + 6, y0 + 14);
    out += escaped(panels[p].label) + "</text>\n";
    append_printf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n", left - 4, y0 + 10, hi);
    append_printf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.3g</text>\n", left - 4, y0 + panel_h, lo);
    for (const PlotSeries& s : panels[p].series) {
      append_printf(out, "<polyline fill=\"none\" stroke=\"%s\"%s points=\"", s.color.c_str(), s.dashed ? " stroke-dasharray=\"5,3\"" : "");
      for (std::size_t i = 0; i < std::min(s.t.size(), s.value.size()); ++i)
        if (std::isfinite(s.value[i])) append_printf(out, "%.1f,%.1f ", px(s.t[i]), py(s.value[i]));
      out += "\"/>\n";
    }
  }
  const double yb = top + static_cast<double>(panels.size()) * (panel_h + gap) - gap + 14;
  append_printf(out, "<text x=\"%.1f\" y=\"%.1f\">t = %.1f s</text><text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.1f s</text>\n",
         left, yb, t0, width - right, yb, t1);
  append_printf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">time [s]</text>\n", (left + width - right) / 2, yb);
  return out + "</svg>\n";
}

}  // namespace mimic
