#include "solvers/qcqp_settings.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

namespace deformplan {
namespace {

TEST(QcqpSettings, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(QcqpSettings().IsValid(&why)) << why;
}

struct RejectedSetting {
  std::string field;                           // must appear in the message
  std::function<void(QcqpSettings*)> corrupt;  // one out-of-range value
};

class QcqpSettingsRejects : public testing::TestWithParam<RejectedSetting> {};

TEST_P(QcqpSettingsRejects, NamesTheField) {
  QcqpSettings settings;
  GetParam().corrupt(&settings);
  std::string why;
  EXPECT_FALSE(settings.IsValid(&why));
  EXPECT_NE(why.find("QcqpSettings." + GetParam().field), std::string::npos) << why;
}

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

INSTANTIATE_TEST_SUITE_P(
    EachField, QcqpSettingsRejects,
    testing::Values(
        RejectedSetting{"max_iterations", [](QcqpSettings* s) { s->max_iterations = 0; }},
        RejectedSetting{"feasibility_tolerance",
                        [](QcqpSettings* s) { s->feasibility_tolerance = 0; }},
        RejectedSetting{"feasibility_tolerance",
                        [](QcqpSettings* s) { s->feasibility_tolerance = kNan; }},
        RejectedSetting{"gap_tolerance", [](QcqpSettings* s) { s->gap_tolerance = -1e-9; }},
        RejectedSetting{"infeasibility_tolerance",
                        [](QcqpSettings* s) { s->infeasibility_tolerance = 0; }},
        RejectedSetting{"step_fraction", [](QcqpSettings* s) { s->step_fraction = 1; }},
        RejectedSetting{"min_step_length", [](QcqpSettings* s) { s->min_step_length = 0; }},
        RejectedSetting{"static_regularization",
                        [](QcqpSettings* s) { s->static_regularization = -1e-12; }},
        RejectedSetting{"static_regularization",
                        [](QcqpSettings* s) { s->static_regularization = 1e-2; }},
        RejectedSetting{"warm_start_shift", [](QcqpSettings* s) { s->warm_start_shift = 0; }},
        RejectedSetting{"warm_start_shift", [](QcqpSettings* s) { s->warm_start_shift = 2; }}),
    [](const testing::TestParamInfo<RejectedSetting>& info) {
      return info.param.field + "_" + std::to_string(info.index);
    });

}  // namespace
}  // namespace deformplan
