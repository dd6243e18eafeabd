#include "solvers/plan_plots.h"

#include <glog/logging.h>

#include "core/plot/svg_plot.h"

namespace deformplan {

std::string CostPlotSvg(const std::vector<OuterIterationLog>& log) {
  std::vector<PlotSeries> series(2 + kAllPlanTerms.size());
  series[0].name = "total";
  series[1].name = "dmp (C_DMP)";
  for (size_t k = 0; k < kAllPlanTerms.size(); ++k) series[2 + k].name = ToString(kAllPlanTerms[k]);
  for (const OuterIterationLog& entry : log) {
    for (PlotSeries& s : series) s.x.push_back(entry.iteration);
    series[0].y.push_back(entry.total_cost);
    series[1].y.push_back(entry.dmp_cost);
    for (size_t k = 0; k < kAllPlanTerms.size(); ++k) {
      const auto it = entry.terms.find(kAllPlanTerms[k]);
      series[2 + k].y.push_back(it == entry.terms.end() ? 0.0 : it->second);
    }
  }
  PlotOptions options;
  options.title = "Cost terms per outer iteration";
  options.x_label = "outer iteration";
  options.y_label = "cost (log scale)";
  options.log_y = true;
  return PlotSvg(series, options);
}

std::string ControlPlotSvg(const Eigen::MatrixXd& dmp_targets, double time_step) {
  CHECK_GT(time_step, 0);
  PlotSeries magnitude;
  magnitude.name = "|q(t)| = |D(t; W)|";
  for (Eigen::Index i = 0; i < dmp_targets.cols(); ++i) {
    magnitude.x.push_back(i * time_step);
    magnitude.y.push_back(dmp_targets.col(i).norm());
  }
  PlotOptions options;
  options.title = "Control force of the controller";
  options.x_label = "time t (s)";
  options.y_label = "|q| (generalized force on u)";
  return PlotSvg({magnitude}, options);
}

}  // namespace deformplan
