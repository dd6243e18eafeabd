// Line plots written as SVG: one <polyline> per series, axes with ticks, a legend.
#ifndef DEFORMPLAN_CORE_PLOT_SVG_PLOT_H_
#define DEFORMPLAN_CORE_PLOT_SVG_PLOT_H_

#include <string>
#include <vector>

namespace deformplan {

struct PlotSeries {
  std::string name;
  std::vector<double> x, y;  // Same length; non-finite points are skipped.
};

struct PlotOptions {
  std::string title;
  std::string x_label;
  std::string y_label;
  // Logarithmic y axis over whole decades. A value ≤ 0 is drawn on the bottom edge (the
  // decade below the smallest positive value), so a term that is zero for a while stays one
  // line; a series with no positive value at all is not drawn and is named under the legend.
  bool log_y = false;
  int width = 760;   // Pixels, [200, 4000].
  int height = 440;  // Pixels, [150, 4000].

  bool IsValid(std::string* why) const;
};

// The SVG document. CHECKs that `options` is valid and that each series' x and y have the
// same length.
std::string PlotSvg(const std::vector<PlotSeries>& series, const PlotOptions& options);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_PLOT_SVG_PLOT_H_
