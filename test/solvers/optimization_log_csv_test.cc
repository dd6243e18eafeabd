#include "solvers/optimization_log_csv.h"

#include <cmath>

#include <gtest/gtest.h>

namespace deformplan {
namespace {

std::vector<OuterIterationLog> TwoIterations() {
  OuterIterationLog first;
  first.iteration = 1;
  first.total_cost = 2.5;
  first.terms[PlanTerm::kEom] = 1.5;
  first.contacts = 7;
  first.tau = 0.75;
  first.seconds_trajectory = 0.125;
  first.seconds_total = 0.25;
  first.event = "tau 0.5 -> 0.75, contacts +3";  // Commas inside the quoted event.
  OuterIterationLog second = first;
  second.iteration = 2;
  second.total_cost = 1.25;
  second.event = "";
  return {first, second};
}

TEST(OptimizationLogCsv, ReadsBackWhatItWrites) {
  const std::string csv = OptimizationLogCsv(TwoIterations(), /*phases=*/true);
  StatusOr<OptimizationLogColumns> columns = ParseOptimizationLogCsv(csv, "log.csv");
  ASSERT_TRUE(columns.ok()) << columns.status().message();
  const OptimizationLogColumns& c = columns.value();
  EXPECT_EQ(c.count("event"), 0u);
  EXPECT_EQ(c.at("iteration"), (std::vector<double>{1, 2}));
  EXPECT_EQ(c.at("total"), (std::vector<double>{2.5, 1.25}));
  EXPECT_EQ(c.at(ToString(PlanTerm::kEom)), (std::vector<double>{1.5, 1.5}));
  EXPECT_EQ(c.at(ToString(PlanTerm::kEnv)), (std::vector<double>{0, 0}));
  EXPECT_EQ(c.at("contacts"), (std::vector<double>{7, 7}));
  EXPECT_EQ(c.at("tau"), (std::vector<double>{0.75, 0.75}));
  EXPECT_EQ(c.at("seconds_trajectory"), (std::vector<double>{0.125, 0.125}));
  EXPECT_EQ(c.at("seconds_total"), (std::vector<double>{0.25, 0.25}));
}

TEST(OptimizationLogCsv, PhaseColumnsOfAnLbfgsLogReadAsNan) {
  const std::string csv = OptimizationLogCsv(TwoIterations(), /*phases=*/false);
  StatusOr<OptimizationLogColumns> columns = ParseOptimizationLogCsv(csv, "log.csv");
  ASSERT_TRUE(columns.ok()) << columns.status().message();
  for (const char* name : {"candidates", "qcqp_failures", "seconds_controller", "seconds_forces",
                           "seconds_trajectory"}) {
    ASSERT_EQ(columns.value().at(name).size(), 2u) << name;
    EXPECT_TRUE(std::isnan(columns.value().at(name)[0])) << name;
  }
  EXPECT_EQ(columns.value().at("seconds_total"), (std::vector<double>{0.25, 0.25}));
}

TEST(OptimizationLogCsv, RefusesOtherFilesNamingWhere) {
  StatusOr<OptimizationLogColumns> other = ParseOptimizationLogCsv("a,b\n1,2\n", "x.csv");
  ASSERT_FALSE(other.ok());
  EXPECT_NE(other.status().message().find("x.csv: not a deformplan_optimize log.csv"),
            std::string::npos);

  std::string csv = OptimizationLogCsv(TwoIterations(), /*phases=*/true);
  const std::string bad_row = csv.substr(0, csv.find('\n') + 1) + "1,oops" +
                              csv.substr(csv.find('\n') + 1 + 3);  // Row 2: total "oops…".
  StatusOr<OptimizationLogColumns> bad = ParseOptimizationLogCsv(bad_row, "log.csv");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("log.csv:2: column total: not a number"),
            std::string::npos)
      << bad.status().message();

  StatusOr<OptimizationLogColumns> short_row =
      ParseOptimizationLogCsv(csv.substr(0, csv.find('\n') + 1) + "1,2\n", "log.csv");
  ASSERT_FALSE(short_row.ok());
  EXPECT_NE(short_row.status().message().find("log.csv:2: 2 fields"), std::string::npos);
}

}  // namespace
}  // namespace deformplan
