#include "core/plot/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <glog/logging.h>

#include "core/base/xml_text.h"

namespace deformplan {
namespace {

// Distinguishable line colours (cycled).
const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f",
                                "#393b79", "#637939", "#843c39", "#7b4173"};
constexpr int kLegendWidth = 170;
constexpr int kLeft = 70, kTop = 36, kBottom = 50;

std::string Number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4g", value);
  return text;
}

// A tick step of 1, 2 or 5 × 10^k giving about `count` ticks over `span`.
double NiceStep(double span, int count) {
  const double raw = span / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
};

}  // namespace

bool PlotOptions::IsValid(std::string* why) const {
  if (width < 200 || width > 4000 || height < 150 || height > 4000) {
    *why = "plot size " + std::to_string(width) + " x " + std::to_string(height) +
           " is not in [200, 4000] x [150, 4000]";
    return false;
  }
  return true;
}

std::string PlotSvg(const std::vector<PlotSeries>& series, const PlotOptions& options) {
  std::string why;
  CHECK(options.IsValid(&why)) << why;
  Range xs, ys;
  std::vector<bool> drawn(series.size(), false);
  for (size_t s = 0; s < series.size(); ++s) {
    CHECK_EQ(series[s].x.size(), series[s].y.size()) << series[s].name;
    for (size_t k = 0; k < series[s].x.size(); ++k) {
      const double x = series[s].x[k], y = series[s].y[k];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      xs.Add(x);
      if (!options.log_y || y > 0) {
        ys.Add(options.log_y ? std::log10(y) : y);
        drawn[s] = true;
      }
    }
  }
  if (xs.empty()) xs = {0, 1};
  if (xs.hi == xs.lo) xs.hi = xs.lo + 1;
  if (ys.empty()) ys = {0, 1};
  if (options.log_y) {
    // Whole decades, with one more below for the values ≤ 0.
    ys.lo = std::floor(ys.lo) - 1;
    ys.hi = std::max(std::ceil(ys.hi), ys.lo + 1);
  } else {
    ys.lo = std::min(ys.lo, 0.0);
    if (ys.hi <= ys.lo) ys.hi = ys.lo + 1;
    ys.hi += 0.05 * (ys.hi - ys.lo);
  }
  const double plot_w = options.width - kLeft - kLegendWidth - 20;
  const double plot_h = options.height - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + plot_w * (x - xs.lo) / (xs.hi - xs.lo); };
  const auto py = [&](double v) { return kTop + plot_h * (ys.hi - v) / (ys.hi - ys.lo); };

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.width << "\" height=\""
      << options.height << "\" viewBox=\"0 0 " << options.width << " " << options.height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"" << options.width / 2 << "\" y=\"22\" text-anchor=\"middle\" "
         "font-size=\"15\">" << EscapeXml(options.title) << "</text>\n";
  // Grid and tick labels.
  svg << "<g stroke=\"#e0e0e0\" fill=\"none\">\n";
  std::ostringstream labels;
  // Whole steps when every x is whole (iterations, frames).
  bool whole_x = true;
  for (const PlotSeries& one : series)
    for (double x : one.x) whole_x = whole_x && (!std::isfinite(x) || x == std::floor(x));
  const double x_step = whole_x ? std::max(1.0, NiceStep(xs.hi - xs.lo, 8))
                                : NiceStep(xs.hi - xs.lo, 8);
  for (double x = std::ceil(xs.lo / x_step) * x_step; x <= xs.hi + 1e-9 * x_step; x += x_step) {
    svg << "<line x1=\"" << px(x) << "\" y1=\"" << kTop << "\" x2=\"" << px(x) << "\" y2=\""
        << kTop + plot_h << "\"/>\n";
    labels << "<text x=\"" << px(x) << "\" y=\"" << kTop + plot_h + 16
           << "\" text-anchor=\"middle\">" << Number(x) << "</text>\n";
  }
  const double y_step = options.log_y ? std::max(1.0, std::ceil((ys.hi - ys.lo) / 10))
                                      : NiceStep(ys.hi - ys.lo, 6);
  for (double v = std::ceil(ys.lo / y_step) * y_step; v <= ys.hi + 1e-9 * y_step; v += y_step) {
    svg << "<line x1=\"" << kLeft << "\" y1=\"" << py(v) << "\" x2=\"" << kLeft + plot_w
        << "\" y2=\"" << py(v) << "\"/>\n";
    const std::string text = options.log_y ? "1e" + Number(v) : Number(v);
    labels << "<text x=\"" << kLeft - 6 << "\" y=\"" << py(v) + 4 << "\" text-anchor=\"end\">"
           << text << "</text>\n";
  }
  svg << "</g>\n" << labels.str();
  svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << plot_w << "\" height=\""
      << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n";
  svg << "<text x=\"" << kLeft + plot_w / 2 << "\" y=\"" << options.height - 12
      << "\" text-anchor=\"middle\">" << EscapeXml(options.x_label) << "</text>\n";
  svg << "<text transform=\"translate(16," << kTop + plot_h / 2
      << ") rotate(-90)\" text-anchor=\"middle\">" << EscapeXml(options.y_label) << "</text>\n";

  // One polyline per drawn series, then the legend.
  const double floor_value = ys.lo;
  int legend_row = 0;
  std::vector<std::string> undrawn;
  const double legend_x = kLeft + plot_w + 16;
  for (size_t s = 0; s < series.size(); ++s) {
    if (!drawn[s]) {
      undrawn.push_back(series[s].name);
      continue;
    }
    const char* color = kPalette[s % (sizeof(kPalette) / sizeof(kPalette[0]))];
    svg << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.6\" "
           "data-series=\"" << EscapeXml(series[s].name) << "\" points=\"";
    for (size_t k = 0; k < series[s].x.size(); ++k) {
      const double x = series[s].x[k], y = series[s].y[k];
      if (!std::isfinite(x) || !std::isfinite(y)) continue;
      const double v = !options.log_y ? y : y > 0 ? std::log10(y) : floor_value;
      svg << Number(px(x)) << "," << Number(py(v)) << " ";
    }
    svg << "\"/>\n";
    const double y = kTop + 8 + 18 * legend_row++;
    svg << "<line x1=\"" << legend_x << "\" y1=\"" << y << "\" x2=\"" << legend_x + 22
        << "\" y2=\"" << y << "\" stroke=\"" << color << "\" stroke-width=\"3\"/>\n";
    svg << "<text x=\"" << legend_x + 28 << "\" y=\"" << y + 4 << "\">"
        << EscapeXml(series[s].name) << "</text>\n";
  }
  if (!undrawn.empty()) {
    double y = kTop + 16 + 18 * legend_row;
    svg << "<text x=\"" << legend_x << "\" y=\"" << y << "\" fill=\"#555\">"
        << (options.log_y ? "zero throughout:" : "no data:") << "</text>\n";
    for (const std::string& name : undrawn) {
      y += 15;
      svg << "<text x=\"" << legend_x + 8 << "\" y=\"" << y << "\" fill=\"#555\">"
          << EscapeXml(name) << "</text>\n";
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace deformplan
