#include "solvers/contact_forces_csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(ContactForcesCsv, WritesLoadedContactsAndReadsThemBack) {
  PlanProblem plan;
  plan.contact_candidates = {4, 9, 11};
  ContactForces forces(2, Eigen::Matrix3Xd::Zero(3, 3));
  forces[0].col(1) << 0.5, -0.25, 3.0;
  forces[1].col(0) << 0, 0, 1e-3;
  forces[1].col(2) << 1.0 / 3.0, 0, 2;
  const std::string csv = ContactForcesToCsv(plan, forces);
  StatusOr<std::vector<ContactForceRow>> rows = ContactForcesFromCsv(csv, 12, 2, "forces.csv");
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  ASSERT_EQ(rows.value().size(), 3u);
  EXPECT_EQ(rows.value()[0].frame, 1);  // forces[0] acts at p_1
  EXPECT_EQ(rows.value()[0].vertex, 9);
  EXPECT_EQ(rows.value()[0].force, Eigen::Vector3d(0.5, -0.25, 3.0));
  EXPECT_EQ(rows.value()[1].frame, 2);
  EXPECT_EQ(rows.value()[1].vertex, 4);
  EXPECT_EQ(rows.value()[2].vertex, 11);
  EXPECT_EQ(rows.value()[2].force.x(), 1.0 / 3.0);  // 17 digits round-trip
}

TEST(ContactForcesCsv, NamesTheLineAndValueOfBadRows) {
  const std::string header = "frame,vertex,f_x,f_y,f_z\n";
  EXPECT_THAT(ContactForcesFromCsv("x\n", 5, 3, "f.csv").status().message(),
              testing::HasSubstr("f.csv: line 1"));
  EXPECT_THAT(ContactForcesFromCsv(header + "4,0,1,2,3\n", 5, 3, "f.csv").status().message(),
              testing::HasSubstr("line 2: frame '4'"));
  EXPECT_THAT(ContactForcesFromCsv(header + "1,5,1,2,3\n", 5, 3, "f.csv").status().message(),
              testing::HasSubstr("vertex '5'"));
  EXPECT_THAT(ContactForcesFromCsv(header + "1,2,1,nan,3\n", 5, 3, "f.csv").status().message(),
              testing::HasSubstr("'nan'"));
  EXPECT_THAT(ContactForcesFromCsv(header + "1,2,1\n", 5, 3, "f.csv").status().message(),
              testing::HasSubstr("expected 5 fields"));
}

}  // namespace
}  // namespace deformplan
