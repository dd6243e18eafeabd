#include "solvers/plan_plots.h"

#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

int CountPolylines(const std::string& svg) {
  const std::regex polyline("<polyline ");
  return static_cast<int>(std::distance(std::sregex_iterator(svg.begin(), svg.end(), polyline),
                                        std::sregex_iterator()));
}

TEST(CostPlotSvg, DrawsTotalDmpAndEveryNonZeroTerm) {
  std::vector<OuterIterationLog> log(3);
  for (int k = 0; k < 3; ++k) {
    log[k].iteration = k;
    log[k].total_cost = 10.0 / (k + 1);
    log[k].dmp_cost = 0.1 * k;  // zero at the first iteration
    log[k].terms[PlanTerm::kEom] = 5.0 / (k + 1);
    log[k].terms[PlanTerm::kComTarget] = 1.0 / (k + 1);
    log[k].terms[PlanTerm::kEnv] = 0.0;  // zero throughout
  }
  const std::string svg = CostPlotSvg(log);
  EXPECT_EQ(CountPolylines(svg), 4);  // total, dmp, eom, com_target
  EXPECT_THAT(svg, testing::HasSubstr("data-series=\"" + std::string(ToString(PlanTerm::kEom))));
  EXPECT_THAT(svg, testing::HasSubstr("zero throughout:"));
  EXPECT_THAT(svg, testing::HasSubstr(">" + std::string(ToString(PlanTerm::kEnv)) + "<"));
}

TEST(ControlPlotSvg, OnePointPerFrameEquation) {
  Eigen::MatrixXd targets(2, 5);
  targets << 3, 0, 1, 2, 0, 4, 0, 1, 2, 1;
  const std::string svg = ControlPlotSvg(targets, 0.025);
  EXPECT_EQ(CountPolylines(svg), 1);
  const std::regex points(R"re(points="([^"]*)")re");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(svg, match, points));
  std::istringstream list(match[1].str());
  int count = 0;
  for (std::string p; list >> p;) ++count;
  EXPECT_EQ(count, 5);
}

}  // namespace
}  // namespace deformplan
