#include "core/plot/svg_plot.h"

#include <regex>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

struct Polyline {
  std::string series;
  std::vector<std::pair<double, double>> points;
};

std::vector<Polyline> Polylines(const std::string& svg) {
  std::vector<Polyline> lines;
  const std::regex polyline(R"re(<polyline [^>]*data-series="([^"]*)" points="([^"]*)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), polyline);
       it != std::sregex_iterator(); ++it) {
    Polyline line;
    line.series = (*it)[1];
    std::istringstream points((*it)[2].str());
    for (std::string pair; points >> pair;) {
      const auto comma = pair.find(',');
      line.points.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
    }
    lines.push_back(line);
  }
  return lines;
}

TEST(PlotSvg, OnePolylinePerSeriesInsideThePicture) {
  PlotSeries a{"total", {0, 1, 2, 3}, {10, 4, 1, 0.5}};
  PlotSeries b{"eom", {0, 1, 2, 3}, {8, 2, 0.3, 0.01}};
  PlotOptions options;
  options.log_y = true;
  const std::string svg = PlotSvg({a, b}, options);
  EXPECT_THAT(svg, testing::StartsWith("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  const std::vector<Polyline> lines = Polylines(svg);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].series, "total");
  EXPECT_EQ(lines[1].series, "eom");
  for (const Polyline& line : lines) {
    ASSERT_EQ(line.points.size(), 4u);
    for (const auto& [x, y] : line.points) {
      EXPECT_GE(x, 0);
      EXPECT_LE(x, options.width);
      EXPECT_GE(y, 0);
      EXPECT_LE(y, options.height);
    }
    // x increases with the iteration; y goes up the picture as the value rises.
    EXPECT_LT(line.points[0].first, line.points[3].first);
    EXPECT_LT(line.points[0].second, line.points[3].second);
  }
  // Log scale: the drop 8 → 0.01 of "eom" is log10(800) times the decade 10 → 1 of "total".
  const double decade = lines[0].points[2].second - lines[0].points[0].second;  // 10 → 1
  EXPECT_GT(decade, 0);
  const double eom_two_decades = lines[1].points[3].second - lines[1].points[0].second;  // 8 → 0.01
  EXPECT_NEAR(eom_two_decades / decade, std::log10(8 / 0.01), 1e-2);
}

TEST(PlotSvg, LogScaleDrawsZerosOnTheBottomEdgeAndNamesAllZeroSeries) {
  PlotSeries some{"contact", {0, 1, 2}, {0, 1e-3, 0}};
  PlotSeries none{"collision", {0, 1, 2}, {0, 0, 0}};
  PlotSeries big{"total", {0, 1, 2}, {100, 10, 1}};
  PlotOptions options;
  options.log_y = true;
  const std::string svg = PlotSvg({some, none, big}, options);
  const std::vector<Polyline> lines = Polylines(svg);
  ASSERT_EQ(lines.size(), 2u);  // "collision" has no positive value
  EXPECT_EQ(lines[0].series, "contact");
  ASSERT_EQ(lines[0].points.size(), 3u);
  // Both zeros at the same, lowest y, below the positive value.
  EXPECT_EQ(lines[0].points[0].second, lines[0].points[2].second);
  EXPECT_GT(lines[0].points[0].second, lines[0].points[1].second);
  for (const Polyline& line : lines)
    for (const auto& point : line.points) EXPECT_LE(point.second, options.height);
  EXPECT_THAT(svg, testing::HasSubstr("zero throughout:"));
  EXPECT_THAT(svg, testing::HasSubstr(">collision<"));
}

TEST(PlotSvg, LinearScaleSkipsNonFinitePointsAndEscapesNames) {
  PlotSeries s{"|q| <N>", {0, 1, 2, 3}, {1, std::nan(""), 3, 2}};
  const std::string svg = PlotSvg({s}, PlotOptions());
  const std::vector<Polyline> lines = Polylines(svg);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].points.size(), 3u);
  EXPECT_THAT(svg, testing::HasSubstr("|q| &lt;N&gt;"));
}

TEST(PlotSvg, WholeNumbersOfIterationsGetWholeTicks) {
  const std::string svg = PlotSvg({PlotSeries{"total", {0, 1, 2}, {30, 20, 10}}}, PlotOptions());
  EXPECT_THAT(svg, testing::HasSubstr(">1</text>"));
  EXPECT_THAT(svg, testing::Not(testing::HasSubstr(">0.5</text>")));
}

TEST(PlotOptions, RejectsTinySizes) {
  PlotOptions options;
  options.width = 10;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_THAT(why, testing::HasSubstr("10 x 440"));
}

}  // namespace
}  // namespace deformplan
